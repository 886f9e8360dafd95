// The numbers of the sweep's manifests (manifest.csv, setup.csv, values.csv, DONE, sweep.csv's
// varied values): the shortest text that reads back as the same double, in plain notation where
// that is shortest (200 is "200", not "2e+02"), and bit-identical when read back.
#include "emusim/sweep/SweepText.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

using emusim::shortNumberText;

namespace {

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

TEST_CASE("Sweep numbers read as written: 200 is 200, 1240 is 1240", "[sweep][text]") {
  CHECK(shortNumberText(200) == "200");
  CHECK(shortNumberText(1240) == "1240");
  CHECK(shortNumberText(1200) == "1200");
  CHECK(shortNumberText(0.01) == "0.01");
  CHECK(shortNumberText(-0.1) == "-0.1");
  CHECK(shortNumberText(0.1 + 0.2) == "0.30000000000000004");
  CHECK(shortNumberText(1e-7) == "1e-07");
  CHECK(shortNumberText(1e22) == "1e+22");
  CHECK(shortNumberText(0.0) == "0");
}

TEST_CASE("Sweep numbers round-trip bit for bit", "[sweep][text]") {
  std::mt19937_64 random(20261224);
  std::uniform_int_distribution<std::uint64_t> any;
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    std::uint64_t b = any(random);
    double v = 0;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    const double back = emusim::parseExactNumber(shortNumberText(v), "test");
    REQUIRE(bits(back) == bits(v));
    ++checked;
  }
  for (double v : {200.0, 1240.0, 0.4375, 1.0 / 3, std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::denorm_min(), -0.0}) {
    REQUIRE(bits(emusim::parseExactNumber(shortNumberText(v), "test")) == bits(v));
    ++checked;
  }
  CHECK(checked > 19000);
}
