// elbow_hysteresis_test: the thesis's section 4.1 hysteresis test at the EMU elbow, through
// the Preisach model: start at 35 deg, flex to 74, extend to 45, flex through 64 (t = 60 s,
// the instant of the thesis's Figure 4.2) and on past 74 to 90 (wiping out the 74/45 pair),
// then extend back to 35. Writes, in --output-dir:
//   elbow_trace.csv        time_s,angle_deg,torque_Nm (every turning point is a sample)
//   everett_surface.csv    alpha_deg,beta_deg,everett_Nm on a 1-degree grid
//   interface_t60.csv      the turning points of the history at t = 60 s (interface I(t))
// Plot them with examples/plot_elbow_hysteresis.py (Figures 4.1 and 4.2).
#include "emusim/Error.h"
#include "emusim/suitmodel/FileOutput.h"
#include "emusim/suitmodel/ModelFiles.h"
#include "emusim/suitmodel/PreisachModel.h"
#include "emusim/suitmodel/Units.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

struct Leg {
  double from_deg, to_deg, duration_s;
};

// Half-cosine leg: zero speed at both ends, so each leg end is a true turning point.
double legAngle_deg(const Leg& leg, double s) {
  return leg.from_deg + (leg.to_deg - leg.from_deg) * 0.5 * (1.0 - std::cos(emusim::kPi * s));
}

std::vector<Leg> thesisMotion() {
  // Third leg 45 -> 90 timed so that it passes 64 deg at t = 60 s, as in Figure 4.2.
  const double s64 = std::acos(1.0 - 2.0 * (64.0 - 45.0) / (90.0 - 45.0)) / emusim::kPi;
  return {{35, 74, 20}, {74, 45, 15}, {45, 90, 25.0 / s64}, {90, 35, 30}};
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string dir = "elbow_hysteresis_test_output";
    emusim::SurfaceOptions surface;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--output-dir" && i + 1 < argc) dir = argv[++i];
      else if (a == "--smooth") surface.interpolation = emusim::SurfaceInterpolation::SmoothMonotone;
      else if (a == "--help") {
        std::cout << "usage: elbow_hysteresis_test [--output-dir DIR] [--smooth]\n";
        return 0;
      } else throw emusim::Error("unknown option '" + a + "' (see --help)");
    }
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir))
      throw emusim::Error(dir + ": cannot create the output directory" + (ec ? " (" + ec.message() + ")" : ""));

    const std::string loopFile = emusim::majorLoopFileForJoint("elbow");
    const emusim::PreisachModel model = emusim::PreisachModel::fromMajorLoopFile(loopFile, {}, surface);
    const std::vector<Leg> legs = thesisMotion();
    const double sample_s = 0.1;

    emusim::PreisachHistory history =
        model.makeHistory(emusim::InitialBranch::Ascending, legs.front().from_deg * emusim::kRadPerDeg);
    std::string trace = "time_s,angle_deg,torque_Nm\n";
    std::string interface60;
    double t0 = 0.0;
    std::cout << "elbow hysteresis test (" << loopFile << ")\n";
    for (std::size_t l = 0; l < legs.size(); ++l) {
      const Leg& leg = legs[l];
      const int steps = static_cast<int>(std::ceil(leg.duration_s / sample_s));
      for (int k = (l == 0 ? 0 : 1); k <= steps; ++k) {
        const double s = static_cast<double>(k) / steps, t = t0 + s * leg.duration_s;
        const double angle_deg = legAngle_deg(leg, s);
        const double torque = model.advance(history, angle_deg * emusim::kRadPerDeg);
        trace += emusim::formatFullPrecision(t) + "," + emusim::formatFullPrecision(angle_deg) + "," +
                 emusim::formatFullPrecision(torque) + "\n";
        if (interface60.empty() && t >= 60.0) {
          interface60 = "index,turning_point_deg,torque_Nm,current_angle_deg,time_s\n";
          for (std::size_t p = 0; p < history.size(); ++p)
            interface60 += std::to_string(p) + "," +
                           emusim::formatFullPrecision(history.turningPoints_rad()[p] * emusim::kDegPerRad) + "," +
                           emusim::formatFullPrecision(history.turningTorques_Nm()[p]) + "," +
                           emusim::formatFullPrecision(angle_deg) + "," + emusim::formatFullPrecision(t) + "\n";
        }
      }
      std::printf("  t = %6.2f s  %5.1f -> %5.1f deg  torque at end %8.4f N m  (%zu turning points)\n",
                  t0 + leg.duration_s, leg.from_deg, leg.to_deg, model.torque_Nm(history, leg.to_deg * emusim::kRadPerDeg),
                  history.size());
      t0 += leg.duration_s;
    }

    const emusim::EverettSurface& s = model.surface();
    std::string everett = "alpha_deg,beta_deg,everett_Nm\n";
    const int lo = static_cast<int>(std::round(s.minAngle_rad() * emusim::kDegPerRad));
    const int hi = static_cast<int>(std::round(s.maxAngle_rad() * emusim::kDegPerRad));
    for (int a = lo; a <= hi; ++a)
      for (int b = lo; b <= a; ++b)
        everett += std::to_string(a) + "," + std::to_string(b) + "," +
                   emusim::formatFullPrecision(s.everett_Nm(a * emusim::kRadPerDeg, b * emusim::kRadPerDeg)) + "\n";

    emusim::writeFileAtomically(dir + "/elbow_trace.csv", trace);
    emusim::writeFileAtomically(dir + "/everett_surface.csv", everett);
    emusim::writeFileAtomically(dir + "/interface_t60.csv", interface60);
    std::cout << "wrote " << dir << "/elbow_trace.csv, everett_surface.csv, interface_t60.csv\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
