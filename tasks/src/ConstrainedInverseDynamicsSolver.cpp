#include "emusim/tasks/ConstrainedInverseDynamicsSolver.h"

#include "emusim/foundation/Error.h"

#include <Eigen/Dense>

#include <algorithm>

namespace emusim {

ConstrainedInverseDynamicsSolver::ConstrainedInverseDynamicsSolver(const SimTK::SimbodyMatterSubsystem& matter,
                                                                   std::vector<SimTK::UIndex> actuated)
    : matter_(matter) {
  const int nu = matter.getSystem().getDefaultState().getNU();
  std::vector<bool> isActuated(nu, false);
  for (SimTK::UIndex u : actuated) {
    if (u < 0 || u >= nu) throw Error("constrained inverse dynamics: mobility index " + std::to_string(u) + " out of range");
    if (isActuated[u]) throw Error("constrained inverse dynamics: mobility " + std::to_string(u) + " given twice");
    isActuated[u] = true;
    actuated_.push_back(u);
  }
  for (int u = 0; u < nu; ++u)
    if (!isActuated[u]) unactuated_.push_back(u);
}

ConstrainedInverseDynamicsSolver::Solution ConstrainedInverseDynamicsSolver::solve(
    const SimTK::State& state, const SimTK::Vector& appliedMobilityForces,
    const SimTK::Vector_<SimTK::SpatialVec>& appliedBodyForces, const SimTK::Vector& udot) const {
  SimTK::Vector residual;
  matter_.calcResidualForceIgnoringConstraints(state, appliedMobilityForces, appliedBodyForces, udot, residual);
  // G^T by columns: one multiplyByGTranspose per constraint equation (18 for the two-handed
  // astronaut), fewer operator calls than calcG's one per mobility (37).
  SimTK::Matrix Gt;
  matter_.calcGTranspose(state, Gt);
  const int mc = Gt.ncol(), na = static_cast<int>(actuated_.size()), nn = static_cast<int>(unactuated_.size());
  Eigen::MatrixXd A(na, mc), C(nn, mc);
  Eigen::VectorXd rA(na), rU(nn);
  for (int i = 0; i < na; ++i) {
    rA[i] = residual[actuated_[i]];
    for (int j = 0; j < mc; ++j) A(i, j) = Gt(actuated_[i], j);
  }
  for (int i = 0; i < nn; ++i) {
    rU[i] = residual[unactuated_[i]];
    for (int j = 0; j < mc; ++j) C(i, j) = Gt(unactuated_[i], j);
  }
  Solution s;
  if (mc == 0) {  // a tree: nothing to split, the residual is the answer
    s.tau.assign(rA.data(), rA.data() + na);
    s.unactuatedResidual = rU.norm();
    return s;
  }
  // min |rA + A l|^2  s.t.  rU + C l = 0   (KKT system, minimum-norm solution).
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(mc + nn, mc + nn);
  K.topLeftCorner(mc, mc) = A.transpose() * A;
  K.topRightCorner(mc, nn) = C.transpose();
  K.bottomLeftCorner(nn, mc) = C;
  Eigen::VectorXd rhs(mc + nn);
  rhs << -A.transpose() * rA, -rU;
  const Eigen::VectorXd lambda = K.completeOrthogonalDecomposition().solve(rhs).head(mc);
  const Eigen::VectorXd tau = rA + A * lambda;
  s.tau.assign(tau.data(), tau.data() + na);
  s.lambda.assign(lambda.data(), lambda.data() + mc);
  s.unactuatedResidual = nn > 0 ? (rU + C * lambda).norm() : 0.0;
  return s;
}

}  // namespace emusim
