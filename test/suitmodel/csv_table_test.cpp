#include "emusim/foundation/Error.h"
#include "emusim/foundation/CsvTable.h"

#include "emusim/foundation/NumberFormat.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

using emusim::CsvTable;
using Catch::Matchers::Contains;

TEST_CASE("CsvTable reads comments, header and numbers with their line numbers") {
  const CsvTable t = CsvTable::parse("# source: test\n# second\nangle_deg, torque_Nm\n1,2.5\n\n3,-4e-1\n", "mem");
  REQUIRE(t.comments().size() == 2);
  CHECK(t.comments()[0] == "source: test");
  REQUIRE(t.header() == std::vector<std::string>{"angle_deg", "torque_Nm"});
  REQUIRE(t.rowCount() == 2);
  CHECK(t.column("torque_Nm") == std::vector<double>{2.5, -0.4});
  CHECK(t.lineOfRow(1) == 6);
}

TEST_CASE("CsvTable rejects malformed input naming the source, line and column") {
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,2\n3\n", "f.csv"), Contains("f.csv:3") && Contains("expected 2 fields"));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,2\n1,x2\n", "f.csv").column("b"),
                    Contains("f.csv:3") && Contains("column 'b'") && Contains("not a number"));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,nan\n", "f.csv").column("b"), Contains("f.csv:2") && Contains("not finite"));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,inf\n", "f.csv").column("b"), Contains("not finite"));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,1e999\n", "f.csv").column("b"), Contains("f.csv:2") && Contains("not finite"));
  // An underflow is not an error: the nearest double (here a denormal) is kept.
  CHECK(CsvTable::parse("a,b\n1,1e-320\n", "f.csv").column("b")[0] == std::strtod("1e-320", nullptr));
  CHECK_THROWS_WITH(CsvTable::parse("a,a\n1,2\n", "f.csv"), Contains("duplicate column 'a'"));
  CHECK_THROWS_WITH(CsvTable::parse("# only a comment\n", "f.csv"), Contains("no header"));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n", "f.csv"), Contains("no data rows"));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,\n", "f.csv").column("b"), Contains("column 'b'"));
  // Text columns are kept as written.
  CHECK(CsvTable::parse("name,x\nelbow,1\n", "f.csv").textColumn("name") == std::vector<std::string>{"elbow"});
}

TEST_CASE("CsvTable reads quoted text fields with commas and quotes") {
  const CsvTable t = CsvTable::parse("name,value,source\nmass,1200,\"Smith, Jones & \"\"X\"\" 1997\"\n", "f.csv");
  CHECK(t.textColumn("source") == std::vector<std::string>{"Smith, Jones & \"X\" 1997"});
  CHECK(t.column("value") == std::vector<double>{1200});
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,\"open\n", "f.csv"), Contains("f.csv:2") && Contains("unterminated"));
}

TEST_CASE("CsvTable reports a missing column and an unreadable file") {
  const CsvTable t = CsvTable::parse("a,b\n1,2\n", "f.csv");
  CHECK_THROWS_WITH(t.column("angle_deg"), Contains("missing column 'angle_deg'") && Contains("a,b"));
  CHECK_THROWS_WITH(CsvTable::readFile("/nonexistent/dir/x.csv"), Contains("/nonexistent/dir/x.csv") && Contains("cannot open"));
}

TEST_CASE("CsvTable reads back every double that formatFullPrecision writes, to the last bit") {
  using L = std::numeric_limits<double>;
  std::vector<double> values{0.0, -0.0, L::min(), -L::min(), L::denorm_min(), -L::denorm_min(), L::max(), L::lowest(),
                             L::epsilon(), 1e-320, 0.1, 1.0 / 3.0};
  std::mt19937_64 rng(17);
  while (values.size() < 5000) {  // random bit patterns: every exponent, subnormals included
    double v = 0;
    const std::uint64_t b = rng();
    std::memcpy(&v, &b, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  std::string text = "i,x\n";
  for (std::size_t i = 0; i < values.size(); ++i)
    text += std::to_string(i) + "," + emusim::formatFullPrecision(values[i]) + "\n";
  const std::vector<double> x = CsvTable::parse(text, "mem").column("x");
  REQUIRE(x.size() == values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    INFO(emusim::formatFullPrecision(values[i]));
    REQUIRE(std::memcmp(&x[i], &values[i], sizeof(double)) == 0);
  }
}

TEST_CASE("CsvTable reads the numbers that only strtod reads as before") {
  // A quoted field keeps its blanks (strtod skips them), '+', hex, an underflow to zero.
  const CsvTable t = CsvTable::parse("a,b,c,d\n\" 1\",+2,0x10,1e-400\n", "f.csv");
  CHECK(t.value(0, 0) == 1.0);
  CHECK(t.value(0, 1) == 2.0);
  CHECK(t.value(0, 2) == 16.0);
  CHECK(t.value(0, 3) == 0.0);
  CHECK(t.text(0, 0) == " 1");
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,\"2 \"\n", "f.csv").value(0, 1),
                    Contains("f.csv:2: column 'b': '2 ' is not a number"));
  CHECK_THROWS_WITH(CsvTable::parse("a,b\n1,-1e999\n", "f.csv").value(0, 1),
                    Contains("f.csv:2: column 'b': value '-1e999' is not finite"));
}
