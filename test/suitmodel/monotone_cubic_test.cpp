#include "emusim/suitmodel/MonotoneCubic.h"

#include <catch2/catch.hpp>
#include <cmath>

using emusim::MonotoneCubic;

TEST_CASE("MonotoneCubic interpolates the data exactly and reproduces straight lines") {
  const MonotoneCubic line({0, 1, 3, 4}, {1, 3, 7, 9});  // y = 2x + 1
  for (double t : {0.0, 0.3, 1.0, 2.2, 3.9, 4.0}) CHECK(line.value(t) == Approx(2 * t + 1).margin(1e-14));
  CHECK(line.derivative(2.5) == Approx(2.0).margin(1e-14));
  CHECK(line.integral() == Approx(4 * 4 + 4).margin(1e-13));  // int_0^4 (2x+1) dx
}

TEST_CASE("MonotoneCubic is monotone on monotone data and never overshoots a peak") {
  // Steep-flat data on which an unlimited cubic spline overshoots.
  const MonotoneCubic up({0, 1, 2, 3, 4}, {0, 0.1, 5, 5.05, 10});
  double previous = up.value(0);
  for (int k = 1; k <= 4000; ++k) {
    const double v = up.value(k * 1e-3);
    CHECK(v >= previous - 1e-14);
    previous = v;
  }
  const MonotoneCubic peak({0, 1, 2, 3}, {0, 3, 3.2, 0});
  for (int k = 0; k <= 3000; ++k) CHECK(peak.value(k * 1e-3) <= 3.2 + 1e-14);
  // Outside the range: clamped values (saturation) and zero slope.
  CHECK(peak.value(-1) == 0.0);
  CHECK(peak.value(10) == 0.0);
  CHECK(up.derivative(5) == 0.0);
}

TEST_CASE("MonotoneCubic is C1: left and right slopes agree at the data points") {
  const MonotoneCubic f({0, 1, 2.5, 3, 5}, {0, 2, 2.5, 4, 4.2});
  for (double node : {1.0, 2.5, 3.0}) {
    const double h = 1e-7;
    const double left = (f.value(node) - f.value(node - h)) / h;
    const double right = (f.value(node + h) - f.value(node)) / h;
    CHECK(left == Approx(right).margin(1e-5));  // O(h * f'') finite-difference error
  }
}
