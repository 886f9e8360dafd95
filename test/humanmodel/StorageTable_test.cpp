// StorageTable: OpenSim storage files round-trip bit-exactly; malformed files are rejected
// with file and line.
#include "emusim/foundation/Error.h"
#include "emusim/foundation/NumberFormat.h"
#include "emusim/foundation/StorageTable.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

using emusim::StorageTable;

TEST_CASE("storage file: write then read returns the same numbers to the last bit") {
  StorageTable t;
  t.name = "Inverse Dynamics";
  t.labels = {"time", "a_moment", "b_force"};
  t.rows = {{0.0, 1.0 / 3.0, -2.5e-17}, {0.01, M_PI, 6.02214076e23}};
  t.description = {"a free description line"};
  const std::string path = "humanmodel_test_roundtrip.sto";
  t.writeFile(path);
  const StorageTable r = StorageTable::readFile(path);
  CHECK(r.name == "Inverse Dynamics");
  CHECK(r.labels == t.labels);
  CHECK(r.rows == t.rows);  // %.17g round-trips doubles exactly
  CHECK(r.inDegreesGiven);
  CHECK_FALSE(r.inDegrees);
  CHECK(r.description == t.description);
  std::remove(path.c_str());
}

TEST_CASE("storage file errors name the file and line") {
  CHECK_THROWS_WITH(StorageTable::parse("x\nversion=1\ntime\ta\n0\t1\n", "s.sto"),
                    Catch::Contains("s.sto") && Catch::Contains("endheader"));
  CHECK_THROWS_WITH(StorageTable::parse("x\nendheader\ntime\ta\n0\t1\n0.1\n", "s.sto"),
                    Catch::Contains("s.sto:5") && Catch::Contains("1 values"));
  CHECK_THROWS_WITH(StorageTable::parse("x\nendheader\ntime\ta\n0\tnan\n", "s.sto"),
                    Catch::Contains("s.sto:4") && Catch::Contains("'a'"));
  CHECK_THROWS_WITH(StorageTable::parse("x\nnRows=3\nendheader\ntime\ta\n0\t1\n", "s.sto"),
                    Catch::Contains("nRows=3"));
  CHECK_THROWS_WITH(StorageTable::parse("x\nendheader\nt\ta\n0\t1\n", "s.sto"),
                    Catch::Contains("starting with 'time'"));
  CHECK_THROWS_WITH(StorageTable().writeFile("/nonexistent-dir/x.sto"),
                    Catch::Contains("/nonexistent-dir/x.sto"));
}

// --- Number text of the writers and readers (NumberFormat.h): exact round trips. ---

namespace {

std::uint64_t bitsOf(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Finite doubles from every part of the range: the extremes, subnormals, signed zeros, values
// next to powers of ten and two, random bit patterns (every exponent equally likely) and random
// decimal-looking values of every magnitude. Fixed seed: the same numbers on every run.
std::vector<double> sampleDoubles() {
  using L = std::numeric_limits<double>;
  std::vector<double> out{0.0, -0.0, L::min(), -L::min(), L::denorm_min(), -L::denorm_min(), L::max(),
                          L::lowest(), L::epsilon(), 1.0, -1.0, 0.1, 1.0 / 3.0, 2.0 / 3.0, 9007199254740993.0,
                          std::nextafter(L::min(), 0.0), std::nextafter(0.0, 1.0) * 3, 5e-324, 1e-320,
                          2.2250738585072011e-308, 1.7976931348623157e308, 123456789012345678.0};
  for (int e = -324; e <= 308; ++e) {
    const double p = std::pow(10.0, e);
    out.insert(out.end(), {p, std::nextafter(p, 0.0), std::nextafter(p, L::infinity()), -p});
  }
  for (int e = -1074; e <= 1023; e += 7) out.push_back(std::ldexp(1.0, e));
  std::mt19937_64 rng(20261217);
  while (out.size() < 20000) {
    double v = 0;
    const std::uint64_t b = rng();
    std::memcpy(&v, &b, sizeof v);
    if (std::isfinite(v)) out.push_back(v);
    std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
    std::uniform_int_distribution<int> exponent(-320, 305);
    out.push_back(mantissa(rng) * std::pow(10.0, exponent(rng)));
  }
  return out;
}

}  // namespace

TEST_CASE("formatFullPrecision writes printf's %.17g text, byte for byte") {
  for (double v : sampleDoubles()) {
    char expected[64];
    std::snprintf(expected, sizeof expected, "%.17g", v);
    INFO(expected);
    REQUIRE(emusim::formatFullPrecision(v) == expected);
    std::string appended = "x";
    emusim::appendFullPrecision(appended, v);
    REQUIRE(appended == std::string("x") + expected);
  }
  // Non-finite values appear only in the writers' error messages; their text is printf's too.
  CHECK(emusim::formatFullPrecision(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(emusim::formatFullPrecision(-std::numeric_limits<double>::infinity()) == "-inf");
  CHECK(emusim::formatFullPrecision(std::numeric_limits<double>::quiet_NaN()) == "nan");
}

TEST_CASE("parseNumber reads the double and the characters that strtod reads") {
  std::vector<std::string> texts{"+1",     " 1",     "0x1p3", "0X1A", "1e-320", "1e-400", "-1e-400", "1e999",
                                 "-1e999", "-0",     "0",     "inf",  "-inf",   "nan",    "-nan",    "infinity",
                                 "1.5abc", ".5",     "5.",    "-.5e3", "1e",    "1e+",    "00012",   "1,2",
                                 "1\t2",   "-",      ".",     "",      "e5",    "1e5x",   "1.5e-5\r", "+.5"};
  for (double v : sampleDoubles()) texts.push_back(emusim::formatFullPrecision(v));
  for (const std::string& t : texts) {
    INFO("'" << t << "'");
    char* strtodEnd = nullptr;
    const double expected = std::strtod(t.c_str(), &strtodEnd);
    const char* end = nullptr;
    const double got = emusim::parseNumber(t.data(), t.data() + t.size(), &end);
    REQUIRE(end - t.data() == strtodEnd - t.c_str());
    if (std::isnan(expected)) REQUIRE(std::isnan(got));
    else REQUIRE(bitsOf(got) == bitsOf(expected));
  }
  // The end of the range is the end of the text, even where strtod would go on.
  const std::string line = "12\n34";
  const char* end = nullptr;
  CHECK(emusim::parseNumber(line.data(), line.data() + 1, &end) == 1.0);
  CHECK(end == line.data() + 1);
}

TEST_CASE("storage file: doubles of every magnitude, subnormals and signed zeros round-trip exactly") {
  const std::vector<double> values = sampleDoubles();
  StorageTable t;
  t.labels = {"time", "a", "b", "c", "d"};
  for (std::size_t i = 0; i + 4 <= values.size(); i += 4)
    t.rows.push_back({static_cast<double>(i), values[i], values[i + 1], values[i + 2], values[i + 3]});
  const std::string path = "humanmodel_test_roundtrip_magnitudes.sto";
  t.writeFile(path);
  const StorageTable r = StorageTable::readFile(path);
  std::remove(path.c_str());
  REQUIRE(r.rows.size() == t.rows.size());
  for (std::size_t k = 0; k < t.rows.size(); ++k)
    for (std::size_t c = 0; c < t.labels.size(); ++c) {
      INFO("row " << k << " column " << c << ": " << emusim::formatFullPrecision(t.rows[k][c]));
      REQUIRE(bitsOf(r.rows[k][c]) == bitsOf(t.rows[k][c]));
    }
}

TEST_CASE("storage file: numbers that only strtod reads are read as before") {
  // A leading '+', hex, an underflow to a subnormal or to zero, CRLF line ends, comma separators.
  const StorageTable t =
      StorageTable::parse("x\r\nendheader\r\ntime\ta\tb\tc\r\n+0\t0x10\t1e-320\t1e-400\r\n1,2,3,-4\r\n", "s.sto");
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[0] == std::vector<double>{0.0, 16.0, std::strtod("1e-320", nullptr), 0.0});
  CHECK(t.rows[1] == std::vector<double>{1.0, 2.0, 3.0, -4.0});
  CHECK_THROWS_WITH(StorageTable::parse("x\nendheader\ntime\ta\n0\t1e999\n", "s.sto"),
                    Catch::Contains("s.sto:4: column 2 ('a') is not a finite number: '1e999'"));
  CHECK_THROWS_WITH(StorageTable::parse("x\nendheader\ntime\ta\n0\t1.5abc\n", "s.sto"),
                    Catch::Contains("s.sto:4: column 3 ('?') is not a finite number: 'abc'"));
}
