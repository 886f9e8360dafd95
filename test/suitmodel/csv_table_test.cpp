#include "emusim/foundation/Error.h"
#include "emusim/foundation/CsvTable.h"

#include <catch2/catch.hpp>
#include <cstdlib>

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
