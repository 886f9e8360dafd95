// The last line of a table file (issue 25): CsvTable and StorageTable read their files through
// readTextFile (TextFile.h), and a last line without a final newline, LF or CRLF, one data row or
// several, is a row like any other: none dropped, its values exact, and an error on it names its
// own line number. Values are compared exactly: the readers copy what parseNumber (strtod's
// correctly rounded result) gives, and the literals below are rounded the same way.
#include "emusim/foundation/CsvTable.h"
#include "emusim/foundation/Error.h"
#include "emusim/foundation/StorageTable.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

using emusim::CsvTable;
using emusim::StorageTable;

namespace {

// A file with exactly these bytes (binary: no newline translation), removed at the end.
class BytesFile {
public:
  BytesFile(const std::string& name, const std::string& bytes)
      : path_("/tmp/emusim_last_line_" + std::to_string(::getpid()) + "_" + name) {
    std::ofstream(path_, std::ios::binary) << bytes;
  }
  ~BytesFile() { std::remove(path_.c_str()); }
  BytesFile(const BytesFile&) = delete;
  BytesFile& operator=(const BytesFile&) = delete;
  const std::string& path() const { return path_; }

private:
  std::string path_;
};

// The text with every "\n" written as "\r\n".
std::string crlf(const std::string& lf) {
  std::string out;
  for (char c : lf) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

// The message of the emusim::Error `f` throws ("" if none).
template <class F>
std::string messageOf(F f) {
  try {
    f();
  } catch (const emusim::Error& e) {
    return e.what();
  }
  return "";
}

struct Ending {
  const char* name;
  bool crlf;
  bool finalNewline;
};
const Ending kEndings[] = {
    {"LF, final newline", false, true},
    {"LF, no final newline", false, false},
    {"CRLF, final CRLF", true, true},
    {"CRLF, no final CRLF", true, false},
};

// `lines` joined by the ending's line break, with or without one after the last line.
std::string withEnding(const std::vector<std::string>& lines, const Ending& e) {
  std::string lf;
  for (std::size_t i = 0; i < lines.size(); ++i) lf += lines[i] + (i + 1 < lines.size() || e.finalNewline ? "\n" : "");
  return e.crlf ? crlf(lf) : lf;
}

}  // namespace

TEST_CASE("CSV file: the last line is a row with or without a final newline, LF or CRLF") {
  for (const Ending& e : kEndings) {
    SECTION(std::string(e.name) + ": one data row") {
      const BytesFile f("one.csv", withEnding({"time,x,name", "0.25,-1.5e-3,last"}, e));
      const CsvTable t = CsvTable::readFile(f.path());
      REQUIRE(t.rowCount() == 1);
      CHECK(t.header() == std::vector<std::string>{"time", "x", "name"});
      CHECK(t.column("time") == std::vector<double>{0.25});
      CHECK(t.column("x") == std::vector<double>{-1.5e-3});
      CHECK(t.text(0, 2) == "last");  // no '\r' left on the last field
      CHECK(t.lineOfRow(0) == 2);
    }
    SECTION(std::string(e.name) + ": several rows, comments and blank lines before them") {
      const BytesFile f("several.csv",
                        withEnding({"# provenance", "", "time,x", "0,1", "", "0.1,2.5", "0.2,-3", "0.30000000000000004,7e-9"}, e));
      const CsvTable t = CsvTable::readFile(f.path());
      REQUIRE(t.rowCount() == 4);
      CHECK(t.comments() == std::vector<std::string>{"provenance"});
      CHECK(t.column("time") == std::vector<double>{0.0, 0.1, 0.2, 0.30000000000000004});
      CHECK(t.column("x") == std::vector<double>{1.0, 2.5, -3.0, 7e-9});
      CHECK(t.textColumn("x").back() == "7e-9");
      const std::vector<std::size_t> lines{t.lineOfRow(0), t.lineOfRow(1), t.lineOfRow(2), t.lineOfRow(3)};
      CHECK(lines == std::vector<std::size_t>{4, 6, 7, 8});
      // The same text parsed in memory gives the same table.
      const CsvTable p = CsvTable::parse(withEnding({"# provenance", "", "time,x", "0,1", "", "0.1,2.5", "0.2,-3",
                                                     "0.30000000000000004,7e-9"},
                                                    e),
                                         f.path());
      CHECK(p.column("x") == t.column("x"));
      CHECK(p.lineOfRow(3) == 8);
    }
  }
}

TEST_CASE("CSV file: an error on the last, newline-less line names that line") {
  for (const Ending& e : kEndings) {
    SECTION(e.name) {
      // A bad value in the last row (line 5: the blank line 3 counts).
      const BytesFile bad("bad_value.csv", withEnding({"time,x", "0,1", "", "0.1,2", "0.2,abc"}, e));
      const CsvTable t = CsvTable::readFile(bad.path());
      REQUIRE(t.rowCount() == 3);
      CHECK(messageOf([&] { t.column("x"); }) == bad.path() + ":5: column 'x': 'abc' is not a number");
      CHECK(t.column("time") == std::vector<double>{0.0, 0.1, 0.2});
      // One row only, its value not finite.
      const BytesFile inf("bad_inf.csv", withEnding({"time,x", "0,1e999"}, e));
      CHECK(messageOf([&] { CsvTable::readFile(inf.path()).column("x"); }) ==
            inf.path() + ":2: column 'x': value '1e999' is not finite");
      // A short last row and an unterminated quote on the last line: rejected when read.
      const BytesFile ragged("ragged.csv", withEnding({"time,x", "0,1", "0.1"}, e));
      CHECK(messageOf([&] { CsvTable::readFile(ragged.path()); }) ==
            ragged.path() + ":3: expected 2 fields (as in the header), found 1");
      const BytesFile quote("quote.csv", withEnding({"time,x", "0,1", "0.1,\"2"}, e));
      CHECK(messageOf([&] { CsvTable::readFile(quote.path()); }) == quote.path() + ":3: unterminated quoted field");
    }
  }
}

TEST_CASE("Storage file: the last line is a row with or without a final newline, LF or CRLF") {
  for (const Ending& e : kEndings) {
    SECTION(std::string(e.name) + ": one data row") {
      const BytesFile f("one.sto", withEnding({"one", "nRows=1", "nColumns=2", "endheader", "time\ta", "0.5\t-2.25e-7"}, e));
      const StorageTable t = StorageTable::readFile(f.path());
      REQUIRE(t.rows.size() == 1);  // nRows=1 is also checked against the rows read
      CHECK(t.labels == std::vector<std::string>{"time", "a"});
      CHECK(t.rows[0] == std::vector<double>{0.5, -2.25e-7});
      CHECK(t.lineOfRow(0) == 6);
    }
    SECTION(std::string(e.name) + ": several rows, a blank line before them") {
      const BytesFile f("several.sto", withEnding({"several", "inDegrees=no", "endheader", "time\ta\tb", "",
                                                   "0\t1\t2", "0.01\t3.5\t-4", "0.02\t1e-300\t6.02214076e23"},
                                                  e));
      const StorageTable t = StorageTable::readFile(f.path());
      REQUIRE(t.rows.size() == 3);
      CHECK(t.rows[0] == std::vector<double>{0.0, 1.0, 2.0});
      CHECK(t.rows[1] == std::vector<double>{0.01, 3.5, -4.0});
      CHECK(t.rows[2] == std::vector<double>{0.02, 1e-300, 6.02214076e23});
      CHECK(t.lineOfRow(0) == 6);
      CHECK(t.lineOfRow(2) == 8);
    }
  }
}

TEST_CASE("Storage file: an error on the last, newline-less line names that line") {
  for (const Ending& e : kEndings) {
    SECTION(e.name) {
      const BytesFile bad("bad_value.sto", withEnding({"x", "endheader", "time\ta", "0\t1", "0.1\tabc"}, e));
      CHECK(messageOf([&] { StorageTable::readFile(bad.path()); }) ==
            bad.path() + ":5: column 2 ('a') is not a finite number: 'abc'");
      const BytesFile shortRow("short.sto", withEnding({"x", "endheader", "time\ta", "0\t1", "0.1"}, e));
      CHECK(messageOf([&] { StorageTable::readFile(shortRow.path()); }) ==
            shortRow.path() + ":5: 1 values, but there are 2 column labels");
      // nRows counts the last row too: 2 rows are 2, not 1.
      const BytesFile counted("counted.sto", withEnding({"x", "nRows=1", "endheader", "time\ta", "0\t1", "0.1\t2"}, e));
      CHECK(messageOf([&] { StorageTable::readFile(counted.path()); }) ==
            counted.path() + ": header says nRows=1 but there are 2 data rows");
    }
  }
}
