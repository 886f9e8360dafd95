// Joint work (eq. 4.1-4.2) against closed forms: P linear between frames, split at zero crossings.
#include "emusim/foundation/Error.h"
#include "emusim/tasks/JointWork.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using namespace emusim;

TEST_CASE("Joint work of a power that changes sign inside a frame interval") {
  // One interval, P from +2 W to -1 W over 3 s: linear, zero at t = 2 s.
  // Positive part: triangle 2 s x 2 W / 2 = 2 J; negative part: 1 s x 1 W / 2 = 0.5 J.
  const JointWork w = calcJointWork({0.0, 3.0}, {2.0, -1.0}, {1.0, 1.0});
  CHECK(w.positiveWork_J == Approx(2.0).epsilon(1e-15));
  CHECK(w.negativeWork_J == Approx(-0.5).epsilon(1e-15));
  CHECK(w.work_J == Approx(2.5).epsilon(1e-15));
  CHECK(w.signedWork_J == Approx(1.5).epsilon(1e-15));  // the plain trapezoid of P
  CHECK(w.cumulativeWork_J.back() == w.work_J);
}

TEST_CASE("Joint work of a sinusoidal power converges to the exact integral of |P|") {
  // tau = sin(t), qdot = 1 over [0, 2 pi]: integral |P| = 4 J, positive 2 J, negative -2 J.
  // The frames do not fall on the zero crossing at pi. On each smooth piece the trapezoid's
  // leading error is h^2/12 |f'(end) - f'(start)| (Euler-Maclaurin): 2 h^2/12 per half wave,
  // 4 h^2/12 for |P|. The tolerance is 1.5 times that, for the higher-order terms and the
  // crossing interval.
  for (int n : {7, 70}) {
    std::vector<double> t, tau, u;
    const int frames = 2 * n + 1;
    for (int k = 0; k <= frames; ++k) {
      t.push_back(2 * M_PI * k / frames);
      tau.push_back(std::sin(t.back()));
      u.push_back(1.0);
    }
    const JointWork w = calcJointWork(t, tau, u);
    const double h = 2 * M_PI / frames;
    INFO("frames " << frames);
    CHECK(std::abs(w.work_J - 4.0) < 1.5 * 4.0 * h * h / 12);
    CHECK(std::abs(w.positiveWork_J - 2.0) < 1.5 * 2.0 * h * h / 12);
    CHECK(std::abs(w.negativeWork_J + 2.0) < 1.5 * 2.0 * h * h / 12);
    CHECK(std::abs(w.signedWork_J) < 1e-12);
  }
}

TEST_CASE("Joint work rejects non-finite and unordered input") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(calcJointWork({0.0, 1.0}, {1.0, nan}, {1.0, 1.0}), Catch::Matchers::Contains("frame 1"));
  CHECK_THROWS_WITH(calcJointWork({0.0, 0.0}, {1.0, 1.0}, {1.0, 1.0}), Catch::Matchers::Contains("increase strictly"));
  CHECK_THROWS_AS(calcJointWork({0.0, 1.0}, {1.0}, {1.0, 1.0}), Error);
}
