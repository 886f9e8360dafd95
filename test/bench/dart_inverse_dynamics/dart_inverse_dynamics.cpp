// dart_inverse_dynamics: the comparator that emusim's inverse_dynamics is timed against
// (cmake/benchmark_inverse_dynamics.sh). The same job done with DART 6:
//
//   dart_inverse_dynamics --urdf FILE --kinematics FILE.csv|.mot|.sto --output FILE.sto
//
// Loads the URDF with dart::utils::DartLoader (root link welded to the world, links without
// <inertial> massless, as emusim builds them), zero gravity (emusim's default, orbit), no joint
// damping or springs; every coordinate needs its value, _speed and _acceleration columns (no
// spline). Writes time and <joint>_moment per frame, in the input's column order.
#include "MotionText.h"

#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/utils/urdf/DartLoader.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

dart::dynamics::SkeletonPtr loadSkeleton(const std::string& urdf) {
  // DART warns once that a zero moment of inertia is not physical; the intermediate links of
  // the 3-revolute joints are massless in emusim too (Simbody's Gimbal), so zero is right here.
  const dart::dynamics::Inertia massless(0.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero());
  dart::utils::DartLoader loader(
      dart::utils::DartLoader::Options(nullptr, dart::utils::DartLoader::RootJointType::FIXED, massless));
  dart::dynamics::SkeletonPtr skel = loader.parseSkeleton(
      dart::common::Uri::createFromPath(std::filesystem::absolute(urdf).string()));
  if (!skel) throw std::runtime_error(urdf + ": DartLoader could not load it");
  skel->setGravity(Eigen::Vector3d::Zero());
  return skel;
}

// Where one DOF's value, speed and acceleration are in a row of the motion.
struct DofColumns {
  std::size_t dof, q, u, a;
};

// The coordinates in the input's column order (a column without a _speed/_acceleration suffix).
std::vector<DofColumns> mapColumns(const dart::dynamics::Skeleton& skel, const emusim_bench::MotionText& m) {
  std::vector<DofColumns> out;
  for (std::size_t c = 1; c < m.labels.size(); ++c) {
    const std::string& l = m.labels[c];
    if (l.find("_speed") != std::string::npos || l.find("_acceleration") != std::string::npos) continue;
    const dart::dynamics::DegreeOfFreedom* dof = skel.getDof(l);
    if (!dof) throw std::runtime_error("column '" + l + "' is no DOF of the URDF");
    out.push_back({dof->getIndexInSkeleton(), c, m.column(l + "_speed"), m.column(l + "_acceleration")});
  }
  if (out.size() != skel.getNumDofs())
    throw std::runtime_error("the motion gives " + std::to_string(out.size()) + " of the " +
                             std::to_string(skel.getNumDofs()) + " DOFs");
  return out;
}

int run(int argc, char** argv) {
  std::string urdf, kinematics, output;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--urdf") urdf = argv[i + 1];
    else if (a == "--kinematics") kinematics = argv[i + 1];
    else if (a == "--output") output = argv[i + 1];
    else throw std::runtime_error("unknown option '" + a + "'");
  }
  if (urdf.empty() || kinematics.empty() || output.empty())
    throw std::runtime_error("usage: dart_inverse_dynamics --urdf FILE --kinematics FILE --output FILE.sto");

  const dart::dynamics::SkeletonPtr skel = loadSkeleton(urdf);
  const emusim_bench::MotionText motion = emusim_bench::MotionText::readFile(kinematics);
  const std::vector<DofColumns> dofs = mapColumns(*skel, motion);
  const double scale = motion.inDegrees ? M_PI / 180.0 : 1.0;  // every URDF joint here is revolute

  std::vector<std::string> labels{"time"};
  for (const DofColumns& d : dofs) labels.push_back(skel->getDof(d.dof)->getName() + "_moment");
  const std::size_t n = skel->getNumDofs(), width = motion.labels.size();
  Eigen::VectorXd q(n), u(n), a(n);
  std::vector<double> result;
  result.reserve(motion.frames() * labels.size());
  for (std::size_t r = 0; r < motion.frames(); ++r) {
    const double* row = &motion.values[r * width];
    for (const DofColumns& d : dofs) {
      q[d.dof] = row[d.q] * scale;
      u[d.dof] = row[d.u] * scale;
      a[d.dof] = row[d.a] * scale;
    }
    skel->setPositions(q);
    skel->setVelocities(u);
    skel->setAccelerations(a);
    skel->computeInverseDynamics(false, false, false);
    const Eigen::VectorXd& tau = skel->getForces();
    result.push_back(row[0]);
    for (const DofColumns& d : dofs) result.push_back(tau[d.dof]);
  }
  emusim_bench::writeStorage(output, "Inverse Dynamics (DART)", labels, result);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
