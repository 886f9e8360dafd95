#pragma once
// Synthetic dynamometer recordings for the identification tests and the shipped sample: a
// known Preisach model driven along an angle programme, with Gaussian noise on the measured
// angle and torque. Reproducible on every platform: std::mt19937_64 is fully specified and
// the normal deviates are made here (Box-Muller), not by std::normal_distribution, whose
// algorithm the standard leaves to the library.
#include "emusim/foundation/Units.h"
#include "emusim/suitmodel/PreisachModel.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace emusim::test {

// Legs between consecutive turning angles; each leg is a half-cosine ramp (zero speed at
// the turns, as a dynamometer reverses) or a constant-speed ramp, of mean speed meanSpeed_degPerS.
struct AngleProgramme {
  std::vector<double> turning_deg;
  double meanSpeed_degPerS = 20.0;
  double sampleRate_Hz = 50.0;
  bool constantSpeed = false;  // true: triangle legs (constant speed, abrupt reversals)
};

struct NoiseLevel {
  double torqueSigma_Nm = 0.0;
  double angleSigma_deg = 0.0;
  std::uint64_t seed = 12;
};

struct SyntheticRecording {
  std::vector<double> time_s, trueAngle_deg, angle_deg, trueTorque_Nm, torque_Nm;
};

class GaussianNoise {
public:
  explicit GaussianNoise(std::uint64_t seed) : engine_(seed) {}
  double next() {
    if (spare_) {
      spare_ = false;
      return spareValue_;
    }
    const double u1 = uniform(), u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1)), t = 2.0 * kPi * u2;
    spare_ = true;
    spareValue_ = r * std::sin(t);
    return r * std::cos(t);
  }

private:
  double uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; }  // in (0, 1)
  std::mt19937_64 engine_;
  bool spare_ = false;
  double spareValue_ = 0.0;
};

// The true angle at the programme's sample times (exactly the turning angles at the turns).
inline std::vector<double> programmeAngles_deg(const AngleProgramme& p) {
  std::vector<double> out{p.turning_deg.front()};
  const double dt = 1.0 / p.sampleRate_Hz;
  for (std::size_t k = 0; k + 1 < p.turning_deg.size(); ++k) {
    const double a = p.turning_deg[k], b = p.turning_deg[k + 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(b - a) / p.meanSpeed_degPerS / dt)));
    for (int i = 1; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      out.push_back(a + (b - a) * (p.constantSpeed ? t : 0.5 * (1.0 - std::cos(kPi * t))));
    }
  }
  return out;
}

inline SyntheticRecording synthesize(const PreisachModel& truth, const AngleProgramme& p, const NoiseLevel& noise,
                                     InitialBranch initial = InitialBranch::Ascending) {
  SyntheticRecording r;
  r.trueAngle_deg = programmeAngles_deg(p);
  GaussianNoise gauss(noise.seed);
  PreisachHistory h = truth.makeHistory(initial, r.trueAngle_deg.front() * kRadPerDeg);
  for (std::size_t i = 0; i < r.trueAngle_deg.size(); ++i) {
    r.time_s.push_back(static_cast<double>(i) / p.sampleRate_Hz);
    r.trueTorque_Nm.push_back(truth.advance(h, r.trueAngle_deg[i] * kRadPerDeg));
    r.angle_deg.push_back(r.trueAngle_deg[i] + noise.angleSigma_deg * gauss.next());
    r.torque_Nm.push_back(r.trueTorque_Nm.back() + noise.torqueSigma_Nm * gauss.next());
  }
  return r;
}

// The shipped sample's programme (models/samples/elbow_dynamometer_synthetic.csv): two major
// cycles 0-115 deg, first-order reversal curves from 20, 35, 50, 65, 80, 95 and 105 deg, a
// nested minor loop (90 -> 50 -> 75, higher order: not used by the identification) and a last
// major cycle.
inline AngleProgramme shippedSampleProgramme() {
  AngleProgramme p;
  p.turning_deg = {0, 115, 0, 115, 0, 20, 0, 35, 0, 50, 0, 65, 0, 80, 0, 95, 0, 105, 0, 90, 50, 75, 0, 115, 0};
  return p;
}

inline NoiseLevel shippedSampleNoise() { return {0.15, 0.05, 12}; }

}  // namespace emusim::test
