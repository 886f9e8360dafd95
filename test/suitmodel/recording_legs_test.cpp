// The reversal rule (a hysteresis threshold on the angle) and the classification of the legs.
#include "SyntheticDynamometer.h"
#include "emusim/suitmodel/RecordingLegs.h"
#include "test_support.h"

#include <catch2/catch.hpp>

using namespace emusim;

namespace {

// A programme with 2-s dwells at every turn, where the noise has time to wiggle.
DynamometerRecording withDwells(const std::vector<double>& turning_deg, double angleSigma_deg) {
  std::vector<double> t, a, torque;
  test::GaussianNoise noise(3);
  for (std::size_t k = 0; k + 1 < turning_deg.size(); ++k) {
    for (int i = 0; i < 100; ++i) a.push_back(turning_deg[k] + angleSigma_deg * noise.next());  // dwell
    for (int i = 1; i <= 200; ++i)
      a.push_back(turning_deg[k] + (turning_deg[k + 1] - turning_deg[k]) * i / 200.0 + angleSigma_deg * noise.next());
  }
  for (std::size_t i = 0; i < a.size(); ++i) t.push_back(0.01 * static_cast<double>(i)), torque.push_back(0.0);
  return DynamometerRecording::fromSamples("dwell", t, a, torque);
}

}  // namespace

TEST_CASE("The reversal rule ignores noise inside its threshold and finds every real turn") {
  const std::vector<double> turns{0, 115, 0, 60, 0, 90, 40, 70, 0, 115};
  // Angle noise sigma 0.2 deg: its peak-to-peak over a 2-s dwell is about 1.2 deg (6 sigma), inside
  // the 2-deg default threshold.
  const RecordingLegs legs = RecordingLegs::find(withDwells(turns, 0.2), test::rad(2), test::rad(1));
  REQUIRE(legs.reversalCount() == turns.size() - 2);
  const LegKind expected[] = {LegKind::Increasing, LegKind::MajorDecreasing, LegKind::Increasing,
                              LegKind::ReversalCurve, LegKind::Increasing, LegKind::ReversalCurve,
                              LegKind::HigherOrder, LegKind::HigherOrder, LegKind::Increasing};
  for (std::size_t k = 0; k < legs.legs().size(); ++k) {
    CAPTURE(k);
    CHECK(legs.legs()[k].kind == expected[k]);
    // Each turning point is the extreme sample near the programmed turn (within 4 noise sigmas).
    CHECK(legs.legs()[k].to_rad == Approx(test::rad(turns[k + 1])).margin(test::rad(0.8)));
  }
  // A threshold below the noise's peak-to-peak finds spurious reversals in the dwells: the
  // parameter must exceed it, as documented.
  CHECK(RecordingLegs::find(withDwells(turns, 0.2), test::rad(0.3), test::rad(1)).reversalCount() > turns.size() - 2);
}
