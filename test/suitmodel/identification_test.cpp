// Identification of a suit joint from dynamometer data (SuitJointIdentification): synthetic
// recordings of a known model (the shipped elbow loop's generated family) with stated noise.
#include "SyntheticDynamometer.h"
#include "emusim/foundation/Error.h"
#include "emusim/suitmodel/RecordingReplay.h"
#include "emusim/suitmodel/SuitJointIdentification.h"
#include "test_support.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace emusim;
using Catch::Matchers::Contains;

namespace {

PreisachModel truthModel() { return PreisachModel::fromMajorLoopFile(test::shippedLoop("elbow")); }

DynamometerRecording asRecording(const test::SyntheticRecording& r, const std::string& name = "synthetic") {
  return DynamometerRecording::fromSamples(name, r.time_s, r.angle_deg, r.torque_Nm);
}

PreisachModel identifiedModel(const SuitJointIdentification& id) { return PreisachModel(id.surface()); }

struct Difference {
  double rms_Nm = 0, max_Nm = 0;
};

// Both models along the same true angles, each from the ascending branch at the first angle.
Difference compare(const PreisachModel& a, const PreisachModel& b, const std::vector<double>& angle_deg) {
  PreisachHistory ha = a.makeHistory(InitialBranch::Ascending, test::rad(angle_deg.front()));
  PreisachHistory hb = b.makeHistory(InitialBranch::Ascending, test::rad(angle_deg.front()));
  Difference d;
  for (double x : angle_deg) {
    const double e = a.advance(ha, test::rad(x)) - b.advance(hb, test::rad(x));
    d.rms_Nm += e * e;
    d.max_Nm = std::max(d.max_Nm, std::abs(e));
  }
  d.rms_Nm = std::sqrt(d.rms_Nm / static_cast<double>(angle_deg.size()));
  return d;
}

const test::NoiseLevel kNoise = test::shippedSampleNoise();  // 0.15 N m, 0.05 deg, seed 12

}  // namespace

// Bounds. Each branch node is a local linear fit of the samples within 2 deg: at 20 deg/s and
// 50 Hz a pass gives about 10 samples there (about 5 effective with the triangular weights),
// and the least-covered nodes (high angles, 3 major passes plus the curves above) about 15
// effective samples: standard error sigma / sqrt(15) = 0.04 N m. The model's torque is a
// difference of such values, so its typical error is about 0.04 N m (RMS bound 0.06 N m). Its
// largest error sits where the branches are steepest, at 110-115 deg (about 1.5 N m/deg): the
// range's top end is the largest noisy angle sample, about 2.5 angle sigmas (0.13 deg) above
// the true 115 deg, which shifts the closing of the loop by up to 0.2 N m; with 4 standard
// errors of node noise on top, the max bound is 0.35 N m, i.e. within about 2.3 noise sigmas of
// one sample. Observed over the six seeds: RMS 0.028 .. 0.032 N m, max 0.11 .. 0.17 N m.
constexpr double kHeldOutRms_Nm = 0.06;
constexpr double kHeldOutMax_Nm = 0.35;

TEST_CASE("The identified elbow reproduces a held-out angle sequence of the true model") {
  const PreisachModel truth = truthModel();
  test::NoiseLevel noise = kNoise;
  noise.seed = GENERATE(12, 1, 2, 3, 4, 5);  // the shipped sample's seed and five others
  CAPTURE(noise.seed);
  const SuitJointIdentification id = SuitJointIdentification::fromRecording(
      asRecording(test::synthesize(truth, test::shippedSampleProgramme(), noise)));
  REQUIRE(id.usesMeasuredCurves());
  // The reversal rule finds exactly the programme's 23 interior turning points in the noise.
  CHECK(id.legs().reversalCount() == test::shippedSampleProgramme().turning_deg.size() - 2);
  CHECK(id.legs().count(LegKind::ReversalCurve) == 8);  // 20, 35, ..., 105 and the 90 of the nested loop
  CHECK(id.legs().count(LegKind::HigherOrder) == 2);    // 50 -> 75 and 75 -> 0 of the nested loop
  // The true family is p = 2; fits over these seeds gave 1.965 .. 2.000.
  CAPTURE(id.powerLawExponent());
  CHECK(id.powerLawExponent() == Approx(2.0).margin(0.15));
  // Not in the identification data: other reversal angles, second- and third-order loops.
  test::AngleProgramme heldOut;
  heldOut.turning_deg = {0, 60, 25, 100, 40, 85, 10, 115, 70, 90, 30, 110, 0, 45, 5};
  const std::vector<double> angles_deg = test::programmeAngles_deg(heldOut);
  const Difference d = compare(identifiedModel(id), truth, angles_deg);
  CAPTURE(d.rms_Nm, d.max_Nm);
  CHECK(d.rms_Nm < kHeldOutRms_Nm);
  CHECK(d.max_Nm < kHeldOutMax_Nm);
  // The bounds separate: the same extracted loop with a wrong family shape (p = 4) misses them.
  FamilyOptions wrong;
  wrong.powerLawExponent = 4.0;
  const PreisachModel wrongModel(std::make_shared<const EverettSurface>(
      EverettSurface::fromFamily(TransitionFamily::generate(id.majorLoop(), wrong))));
  const Difference w = compare(wrongModel, truth, angles_deg);
  CAPTURE(w.rms_Nm, w.max_Nm);
  CHECK(w.rms_Nm > 2 * kHeldOutRms_Nm);
  CHECK(w.max_Nm > 2 * kHeldOutMax_Nm);
}

TEST_CASE("The bounds scale with the noise: triangle legs, 100 Hz, twice the noise") {
  // Another protocol: constant-speed legs at 30 deg/s with abrupt reversals, 100 Hz, sigma
  // 0.3 N m and 0.1 deg. Samples per pass near a node: about 13 (10 above), so the node
  // standard error is about 2 * 0.04 / sqrt(1.3) = 0.07 N m and the top end's outward bias
  // doubles with the angle noise: both bounds double.
  const PreisachModel truth = truthModel();
  test::AngleProgramme p = test::shippedSampleProgramme();
  p.constantSpeed = true;
  p.meanSpeed_degPerS = 30;
  p.sampleRate_Hz = 100;
  test::NoiseLevel noise{0.3, 0.1, GENERATE(12, 1, 2)};
  CAPTURE(noise.seed);
  const SuitJointIdentification id = SuitJointIdentification::fromRecording(asRecording(test::synthesize(truth, p, noise)));
  CHECK(id.legs().count(LegKind::ReversalCurve) == 8);
  test::AngleProgramme heldOut;
  heldOut.turning_deg = {0, 60, 25, 100, 40, 85, 10, 115, 70, 90, 30, 110, 0, 45, 5};
  const Difference d = compare(identifiedModel(id), truth, test::programmeAngles_deg(heldOut));
  CAPTURE(id.powerLawExponent(), d.rms_Nm, d.max_Nm);
  CHECK(d.rms_Nm < 2 * kHeldOutRms_Nm);
  CHECK(d.max_Nm < 2 * kHeldOutMax_Nm);
}

TEST_CASE("The identified elbow reproduces its own input's reversal curves") {
  const PreisachModel truth = truthModel();
  const test::SyntheticRecording r = test::synthesize(truth, test::shippedSampleProgramme(), kNoise);
  const SuitJointIdentification id = SuitJointIdentification::fromRecording(asRecording(r));
  const PreisachModel model = identifiedModel(id);
  for (const MeasuredReversalCurve& c : id.measuredCurves()) {
    // The curve as the data ran it: up from 0 deg to the reversal, down to its lowest angle.
    const double top_deg = std::round(c.reversal_rad * kDegPerRad), bottom_deg = std::round(c.lowest_rad * kDegPerRad);
    test::AngleProgramme forc;
    forc.turning_deg = {0, top_deg, bottom_deg};
    const Difference d = compare(model, truth, test::programmeAngles_deg(forc));
    CAPTURE(top_deg, d.rms_Nm, d.max_Nm);
    CHECK(d.max_Nm < kHeldOutMax_Nm);
  }
  // Against the noisy data themselves: replayed, the error is the noise. RMS of 4559 samples of
  // noise alone is sigma within 1 % (1 / sqrt(2 N)); a model error e adds sqrt(sigma^2 + e^2),
  // so 10 % allows e up to 0.07 N m RMS, the held-out bound.
  const RecordingReplay replay = RecordingReplay::run(model, asRecording(r), id.initialBranch());
  CHECK(replay.rms_Nm == Approx(kNoise.torqueSigma_Nm).epsilon(0.10));
  CHECK(id.branchNoise_Nm() == Approx(kNoise.torqueSigma_Nm).epsilon(0.10));
  // The angle noise from 4557 second differences: a median's relative standard error is about
  // 1.25 / sqrt(N) = 2 % (more with neighbouring differences correlated): 10 %.
  CHECK(id.angleNoise_rad() * kDegPerRad == Approx(kNoise.angleSigma_deg).epsilon(0.10));
}

TEST_CASE("Data with only a major loop give the generated family of the extracted loop") {
  test::AngleProgramme p;
  p.turning_deg = {0, 115, 0, 115, 0, 115, 0};
  const PreisachModel truth = truthModel();
  const SuitJointIdentification id = SuitJointIdentification::fromRecording(asRecording(test::synthesize(truth, p, kNoise)));
  CHECK_FALSE(id.usesMeasuredCurves());
  CHECK(id.powerLawExponent() == FamilyOptions{}.powerLawExponent);
  // Exactly TransitionFamily::generate with the defaults, from the extracted loop.
  const TransitionFamily generated = TransitionFamily::generate(id.majorLoop());
  REQUIRE(generated.curves().size() == id.family().curves().size());
  for (std::size_t k = 0; k < generated.curves().size(); ++k) {
    CHECK(generated.curves()[k].angle_rad == id.family().curves()[k].angle_rad);
    CHECK(generated.curves()[k].torque_Nm == id.family().curves()[k].torque_Nm);
  }
  // Only major descents (their tops lie within the saturation band of the highest angle): the
  // triangle is all extrapolated but for the strip along the top.
  CHECK(id.legs().count(LegKind::ReversalCurve) == 0);
  CHECK(id.coverage().lowestReversal_rad >= id.majorLoop().maxAngle_rad() - test::rad(IdentificationOptions{}.saturationBand_deg));
  CHECK(id.coverage().extrapolatedFraction > 0.95);
  // The true model is itself a generated family, so this one is as good as the held-out bound.
  test::AngleProgramme heldOut;
  heldOut.turning_deg = {0, 60, 25, 100, 40, 115, 0};
  const Difference d = compare(identifiedModel(id), truth, test::programmeAngles_deg(heldOut));
  CAPTURE(d.rms_Nm, d.max_Nm);
  CHECK(d.max_Nm < kHeldOutMax_Nm);
}
