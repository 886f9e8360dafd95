// inverse_dynamics: net generalized force at every coordinate of a URDF model for each frame of
// a recorded motion, written as an OpenSim storage file (<coordinate>_moment / _force columns).
//
//   inverse_dynamics --urdf FILE --kinematics FILE --output FILE.sto
//                    [--gravity GX,GY,GZ] [--suit] [--suit-file FILE]
//
// Defaults: the URDF tree alone (root welded to ground), zero gravity (orbit), no passive
// forces, no suit. --suit welds the EMU components of emu_mass_properties.xml found beside the
// URDF (or --suit-file). Kinematics: CSV in radians or OpenSim .mot/.sto (inDegrees honoured);
// missing speeds/accelerations from a quintic GCV smoothing spline (humanmodel README).
// Bad input: one "error: ..." line on stderr, exit status 1 (2 for usage errors), and no
// output file is written.
#include "emusim/foundation/Error.h"
#include "emusim/humanmodel/HumanModel.h"
#include "emusim/humanmodel/InverseDynamicsSolver.h"
#include "emusim/humanmodel/KinematicsTable.h"
#include "emusim/foundation/StorageTable.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace {

const char* kUsage =
    "usage: inverse_dynamics --urdf FILE --kinematics FILE --output FILE.sto "
    "[--gravity GX,GY,GZ] [--suit] [--suit-file FILE]";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

SimTK::Vec3 parseGravity(const std::string& text) {
  if (!text.empty() && text.back() == ',')  // getline would drop the empty last item
    throw UsageError("--gravity expects three comma-separated numbers, got '" + text + "'");
  std::stringstream ss(text);
  SimTK::Vec3 g;
  std::string part;
  int i = 0;
  while (std::getline(ss, part, ',')) {
    if (i >= 3) throw UsageError("--gravity expects three comma-separated numbers, got '" + text + "'");
    char* end = nullptr;
    const double v = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(v))
      throw UsageError("--gravity expects three comma-separated numbers (m/s^2), got '" + text + "'");
    g[i++] = v;
  }
  if (i != 3) throw UsageError("--gravity expects three comma-separated numbers, got '" + text + "'");
  return g;
}

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

int run(int argc, char** argv) {
  std::string urdf, kinematics, output, suitFile;
  bool suit = false;
  SimTK::Vec3 gravity(0);
  std::string gravityText = "0,0,0";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--urdf") urdf = value();
    else if (a == "--kinematics") kinematics = value();
    else if (a == "--output") output = value();
    else if (a == "--gravity") { gravityText = value(); gravity = parseGravity(gravityText); }
    else if (a == "--suit") suit = true;
    else if (a == "--suit-file") { suitFile = value(); suit = true; }
    else if (a == "--help" || a == "-h") { std::cout << kUsage << "\n"; return 0; }
    else throw UsageError("unknown option '" + a + "'");
  }
  if (urdf.empty() || kinematics.empty() || output.empty())
    throw UsageError("--urdf, --kinematics and --output are required");

  emusim::HumanModelOptions options;
  options.gravity_G = gravity;
  if (suit) {
    if (suitFile.empty()) suitFile = directoryOf(urdf) + "/emu_mass_properties.xml";
    options.suit = emusim::EmuMassProperties::readFile(suitFile);
  }
  const emusim::HumanModel model(emusim::UrdfDescription::readFile(urdf), options);
  const emusim::KinematicsTable table = emusim::KinematicsTable::readFile(kinematics);
  const emusim::CoordinateTrajectory traj = table.toCoordinates(model);

  emusim::InverseDynamicsSolver solver(model);
  const auto& coords = model.getCoordinates();
  const int n = model.getNumCoordinates();
  emusim::StorageTable out;
  out.name = "Inverse Dynamics";
  out.inDegrees = false;
  out.description = {
      "Generalized forces from emusim inverse_dynamics: N m for rotational (_moment), N for "
      "translational (_force) coordinates.",
      "urdf=" + urdf, "kinematics=" + kinematics, "gravity_m_per_s2=" + gravityText,
      std::string("suit=") + (suit ? suitFile : "none"),
      "speeds_from_spline=" + std::to_string(traj.speedsFromSpline) +
          " accelerations_from_spline=" + std::to_string(traj.accelerationsFromSpline) +
          " (quintic GCV smoothing spline, SimTK::SplineFitter)"};
  out.labels.push_back("time");
  for (const auto& c : coords) out.labels.push_back(c.name + (c.rotational ? "_moment" : "_force"));
  SimTK::Vector q(n), u(n), a(n);
  for (std::size_t r = 0; r < traj.time_s.size(); ++r) {
    const int ri = static_cast<int>(r);
    for (int c = 0; c < n; ++c) {
      q[c] = traj.q(ri, c);
      u[c] = traj.qdot(ri, c);
      a[c] = traj.qddot(ri, c);
    }
    const SimTK::Vector& tau = solver.solve(traj.time_s[r], q, u, a);
    std::vector<double> row{traj.time_s[r]};
    for (int c = 0; c < n; ++c) {
      if (!std::isfinite(tau[c]))
        throw emusim::Error("non-finite generalized force at coordinate '" + coords[c].name +
                            "', time " + std::to_string(traj.time_s[r]));
      row.push_back(tau[c]);
    }
    out.rows.push_back(std::move(row));
  }
  out.writeFile(output);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << " (see inverse_dynamics --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::string msg = e.what();
    for (char& ch : msg)
      if (ch == '\n') ch = ' ';
    std::cerr << "error: " << msg << "\n";
    return 1;
  }
}
