// ConsoleTable's rule (the programs' console summaries): 3 significant digits unless set, fixed
// notation in [1e-4, 1e6) and scientific outside it (zeros that are digits kept), and 0 for a magnitude below 1e-9 of the
// column's scale or below the column's own threshold. Strings are compared exactly: the rule is
// the text.
#include "emusim/foundation/ConsoleTable.h"
#include "emusim/foundation/Error.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using emusim::ConsoleTable;

TEST_CASE("ConsoleTable rounds to significant digits in fixed notation where it reads plainly", "[console]") {
  CHECK(ConsoleTable::formatNumber(200, 3) == "200");
  CHECK(ConsoleTable::formatNumber(1240, 3) == "1240");
  CHECK(ConsoleTable::formatNumber(1246, 3) == "1250");
  CHECK(ConsoleTable::formatNumber(4.3149, 3) == "4.31");
  CHECK(ConsoleTable::formatNumber(0.22499999998493636, 3) == "0.225");
  CHECK(ConsoleTable::formatNumber(23.972971711276188, 3) == "24.0");
  CHECK(ConsoleTable::formatNumber(-0.00012345, 3) == "-0.000123");
  CHECK(ConsoleTable::formatNumber(999.6, 3) == "1000");  // the rounding carries into the next power of ten
  CHECK(ConsoleTable::formatNumber(999999.4, 3) == "1.00e+06");
  CHECK(ConsoleTable::formatNumber(2.3994162707312922e-10, 3) == "2.40e-10");
  CHECK(ConsoleTable::formatNumber(1.5e-5, 3) == "1.50e-05");
  CHECK(ConsoleTable::formatNumber(12345678, 3) == "1.23e+07");
  CHECK(ConsoleTable::formatNumber(7.0, 1) == "7");
  CHECK(ConsoleTable::formatNumber(0.1 + 0.2, 17) == "0.30000000000000004");
}

TEST_CASE("ConsoleTable prints zeros and non-finite values plainly", "[console]") {
  CHECK(ConsoleTable::formatNumber(0.0, 3) == "0");
  CHECK(ConsoleTable::formatNumber(-0.0, 3) == "0");
  CHECK(ConsoleTable::formatNumber(3e-7, 3, 1e-6) == "0");
  CHECK(ConsoleTable::formatNumber(-3e-7, 3, 1e-6) == "0");
  CHECK(ConsoleTable::formatNumber(1e-6, 3, 1e-6) == "1.00e-06");  // the threshold itself is a value
  CHECK(ConsoleTable::formatNumber(std::numeric_limits<double>::quiet_NaN(), 3) == "nan");
  CHECK(ConsoleTable::formatNumber(-std::numeric_limits<double>::infinity(), 3) == "-inf");
}

TEST_CASE("ConsoleTable prints values below 1e-9 of the column's scale as 0, per column", "[console]") {
  ConsoleTable t;
  t.textColumn("condition").numberColumn("work_J").numberColumn("tiny").numberColumn("error_m", 2, 1e-6);
  t.addRow({"rigid_unsuited", 4.31, 1.3e-15, 2.4e-10});
  t.addRow({"rigid_suited", 1.3e-15, 2.0e-15, 3.0e-6});
  t.addRow({"n/a row", 0.0, "n/a", 1e-3});
  // work_J: scale 4.31, 1.3e-15 is below 4.31e-9: 0. tiny: scale 2e-15, so its values are
  // values. error_m: its own 1e-6 threshold, 2 digits.
  CHECK(t.text() ==
        "  condition       work_J      tiny  error_m\n"
        "  rigid_unsuited    4.31  1.30e-15        0\n"
        "  rigid_suited         0  2.00e-15  3.0e-06\n"
        "  n/a row              0       n/a   0.0010\n");
  CHECK(t.text("").substr(0, 9) == "condition");
}

TEST_CASE("ConsoleTable's quantity column has no common scale and prints counts exactly", "[console]") {
  ConsoleTable t;
  t.textColumn("quantity").quantityColumn("value").textColumn("unit");
  t.addRow({"samples", 4559.0, "1"});
  t.addRow({"loop_area_J", 5.5168601634754637, "J"});
  t.addRow({"tiny", 1.5e-12, "N m"});
  CHECK(t.text() ==
        "  quantity        value  unit\n"
        "  samples          4559  1\n"
        "  loop_area_J      5.52  J\n"
        "  tiny         1.50e-12  N m\n");
}

TEST_CASE("ConsoleTable refuses a row of the wrong width and an impossible digit count", "[console]") {
  ConsoleTable t;
  t.textColumn("a").numberColumn("b");
  CHECK_THROWS_AS(t.addRow({"x"}), emusim::Error);
  CHECK_THROWS_AS(t.numberColumn("c", 0), emusim::Error);
  CHECK_THROWS_AS(t.numberColumn("c", 18), emusim::Error);
}
