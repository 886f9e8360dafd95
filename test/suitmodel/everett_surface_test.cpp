#include "emusim/suitmodel/EverettSurface.h"
#include "test_support.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace emusim;

namespace {
EverettSurface surfaceFor(const char* joint, SurfaceInterpolation interp, double spacing_deg = 2.0) {
  SurfaceOptions o;
  o.interpolation = interp;
  o.nodeSpacing_deg = spacing_deg;
  return EverettSurface::fromFamily(TransitionFamily::generate(MajorLoop::fromCsvFile(test::shippedLoop(joint))), o);
}
const SurfaceInterpolation kBoth[] = {SurfaceInterpolation::Bilinear, SurfaceInterpolation::SmoothMonotone};
}  // namespace

TEST_CASE("Everett surface boundaries: zero on the diagonal, the major branches on the edges") {
  const MajorLoop loop = MajorLoop::fromCsvFile(test::shippedLoop("elbow"));
  for (SurfaceInterpolation interp : kBoth) {
    const EverettSurface s = surfaceFor("elbow", interp);
    const double lo = s.minAngle_rad(), hi = s.maxAngle_rad();
    CHECK(s.negativeSaturation_Nm() == -2.0);
    CHECK(s.positiveSaturation_Nm() == Approx(15.0).margin(1e-12));
    for (double node : s.nodes_rad()) {
      CHECK(std::abs(s.everett_Nm(node, node)) < 1e-12);
      // E(max, b) = (f+ - decreasing(b)) / 2 ; E(a, min) = (increasing(a) - f-) / 2 (eq. 3.4).
      CHECK(s.everett_Nm(hi, node) == Approx(0.5 * (15.0 - loop.decreasingTorque_Nm(node))).margin(1e-12));
      CHECK(s.everett_Nm(node, lo) == Approx(0.5 * (loop.increasingTorque_Nm(node) + 2.0)).margin(1e-12));
    }
    // Antisymmetric extension and clamping outside the range.
    CHECK(s.everett_Nm(0.3, 1.1) == Approx(-s.everett_Nm(1.1, 0.3)).margin(1e-12));
    CHECK(s.everett_Nm(hi + 1.0, lo - 1.0) == Approx(s.everett_Nm(hi, lo)).margin(1e-15));
  }
}

TEST_CASE("Everett cells reproduce node values, and bilinear diagonal cells are the thesis's planes") {
  const EverettSurface s = surfaceFor("knee", SurfaceInterpolation::Bilinear);
  const auto& x = s.nodes_rad();
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j <= i; ++j) CHECK(s.everett_Nm(x[i], x[j]) == Approx(s.nodeValue_Nm(i, j)).margin(1e-12));
  // Eq. 3.14: on a diagonal cell the value at the centroid of the lower triangle is the mean
  // of its three vertices (exact for a plane; a bilinear patch with D != 0 would differ).
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double ca = (x[i] + 2 * x[i + 1]) / 3, cb = (2 * x[i] + x[i + 1]) / 3;
    CHECK(s.everett_Nm(ca, cb) == Approx(s.nodeValue_Nm(i + 1, i) / 3.0).margin(1e-12));
  }
  const EverettSurface smooth = surfaceFor("knee", SurfaceInterpolation::SmoothMonotone);
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j <= i; ++j) CHECK(smooth.everett_Nm(x[i], x[j]) == Approx(smooth.nodeValue_Nm(i, j)).margin(1e-12));
}

TEST_CASE("O(1) cell lookup is right in a shorter last cell") {
  // Elbow range 0..115 deg on a 2-degree grid: nodes ..., 112, 114, 115.
  const EverettSurface s = surfaceFor("elbow", SurfaceInterpolation::Bilinear);
  REQUIRE(s.nodeCount() == 59);
  CHECK(s.nodes_rad()[57] == Approx(114 * kRadPerDeg));
  CHECK(s.nodes_rad()[58] == Approx(115 * kRadPerDeg));
  const double a = 114.5 * kRadPerDeg, b = 40 * kRadPerDeg;
  const double expected = 0.5 * (s.everett_Nm(114 * kRadPerDeg, b) + s.everett_Nm(115 * kRadPerDeg, b));
  CHECK(s.everett_Nm(a, b) == Approx(expected).margin(1e-12));  // linear along alpha in a cell at a beta node
}

TEST_CASE("The smooth surface is C1 across cell edges where the bilinear one has kinks") {
  const double h = 1e-6, step = 2 * kRadPerDeg;
  double maxJumpSmooth = 0, maxJumpBilinear = 0;
  for (SurfaceInterpolation interp : kBoth) {
    const EverettSurface s = surfaceFor("elbow", interp);
    for (int i = 2; i < 55; ++i) {
      const double edge = i * step, beta = 13.3 * kRadPerDeg;  // an alpha edge, beta inside a cell
      const double left = (s.everett_Nm(edge, beta) - s.everett_Nm(edge - h, beta)) / h;
      const double right = (s.everett_Nm(edge + h, beta) - s.everett_Nm(edge, beta)) / h;
      double& jump = interp == SurfaceInterpolation::Bilinear ? maxJumpBilinear : maxJumpSmooth;
      jump = std::max(jump, std::abs(left - right));
    }
  }
  // Typical slopes are ~5 N m/rad; one-sided differences with h = 1e-6 rad err by ~h*E'' < 1e-4.
  CHECK(maxJumpSmooth < 1e-3);
  CHECK(maxJumpBilinear > 1e-2);  // the test can tell a kink from a smooth join
}

TEST_CASE("Both interpolations are monotone along legs and keep the validity rule on a fine grid") {
  for (const char* joint : {"elbow", "shoulder", "knee"}) {
    for (SurfaceInterpolation interp : kBoth) {
      const EverettSurface s = surfaceFor(joint, interp);
      const double lo = s.minAngle_rad(), hi = s.maxAngle_rad();
      const int n = 400;
      const double h = (hi - lo) / n;
      double minDAlpha = 0, maxDBeta = 0, minMixed = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) {
          const double a = lo + i * h, b = lo + j * h;
          minDAlpha = std::min(minDAlpha, s.everett_Nm(a + h, b) - s.everett_Nm(a, b));
          maxDBeta = std::max(maxDBeta, s.everett_Nm(a, b + h) - s.everett_Nm(a, b));
          if (j < i)
            minMixed = std::min(minMixed, s.everett_Nm(a + h, b + h) - s.everett_Nm(a + h, b) -
                                              s.everett_Nm(a, b + h) + s.everett_Nm(a, b));
        }
      INFO(joint << " interpolation " << static_cast<int>(interp));
      CHECK(minDAlpha >= -1e-12);  // rising legs never lose torque
      CHECK(maxDBeta <= 1e-12);    // falling legs never gain torque
      // Bilinear: exact sign preservation (round-off only). Smooth: zero-twist bicubic cells do
      // not guarantee the mixed sign; where the density vanishes (beta = min) they dip ~2e-9 N m.
      CHECK(minMixed >= (interp == SurfaceInterpolation::Bilinear ? -1e-12 : -1e-8));
      CHECK(s.minMixedDifference_Nm() >= -1e-12);
    }
  }
}

TEST_CASE("A node spacing too fine for memory is rejected before anything is allocated") {
  SurfaceOptions o;
  o.nodeSpacing_deg = 1e-9;  // 1.15e11 nodes over the elbow's 115 deg: once an int overflow
  const TransitionFamily family = TransitionFamily::generate(MajorLoop::fromCsvFile(test::shippedLoop("elbow")));
  CHECK_THROWS_WITH(EverettSurface::fromFamily(family, o),
                    Catch::Matchers::Contains("too fine") && Catch::Matchers::Contains("at most 2001"));
  o.nodeSpacing_deg = 115.0 / 2000;  // 2001 nodes: the largest grid allowed
  CHECK(EverettSurface::fromFamily(family, o).nodeCount() == 2001);
}
