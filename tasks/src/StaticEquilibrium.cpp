#include "emusim/tasks/StaticEquilibrium.h"

#include "emusim/foundation/Error.h"

#include <Eigen/Dense>

#include <cmath>
#include <sstream>

namespace emusim {
namespace {

struct Evaluator {
  const SimTK::MultibodySystem& system;
  const std::vector<SimTK::QIndex>& freeQ;
  const std::vector<SimTK::UIndex>& freeU;
  const std::function<void(SimTK::State&)>& hook;

  void setQ(SimTK::State& s, const Eigen::VectorXd& q) const {
    for (std::size_t i = 0; i < freeQ.size(); ++i) s.updQ()[freeQ[i]] = q[static_cast<Eigen::Index>(i)];
    if (hook) hook(s);
  }
  // r_f = -(applied generalized force) on the free mobilities, at u = 0.
  Eigen::VectorXd forceResidual(SimTK::State& s) const {
    const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
    system.realize(s, SimTK::Stage::Dynamics);
    SimTK::Vector r;
    matter.calcResidualForceIgnoringConstraints(s, system.getMobilityForces(s, SimTK::Stage::Dynamics),
                                                system.getRigidBodyForces(s, SimTK::Stage::Dynamics),
                                                SimTK::Vector(s.getNU(), 0.0), r);
    Eigen::VectorXd out(static_cast<Eigen::Index>(freeU.size()));
    for (std::size_t i = 0; i < freeU.size(); ++i) out[static_cast<Eigen::Index>(i)] = r[freeU[i]];
    return out;
  }
  Eigen::MatrixXd constraintJacobian(const SimTK::State& s) const {  // P_f, mp x n
    SimTK::Matrix P;
    system.getMatterSubsystem().calcP(s, P);
    Eigen::MatrixXd out(P.nrow(), static_cast<Eigen::Index>(freeU.size()));
    for (int j = 0; j < P.nrow(); ++j)
      for (std::size_t i = 0; i < freeU.size(); ++i) out(j, static_cast<Eigen::Index>(i)) = P(j, freeU[i]);
    return out;
  }
  // The holonomic constraints' position errors: the first mp entries of qErr (quaternion
  // normalization errors follow them), the rows of P.
  Eigen::VectorXd constraintError(const SimTK::State& s) const {
    const SimTK::Vector& e = s.getQErr();
    const int mp = e.size() - system.getMatterSubsystem().getNumQuaternionsInUse(s);
    Eigen::VectorXd out(mp);
    for (int j = 0; j < mp; ++j) out[j] = e[j];
    return out;
  }
};

}  // namespace

StaticEquilibriumReport solveStaticEquilibrium(const SimTK::MultibodySystem& system, SimTK::State& state,
                                               const std::vector<SimTK::QIndex>& freeQ,
                                               const std::vector<SimTK::UIndex>& freeU,
                                               const std::function<void(SimTK::State&)>& onPositionsChanged,
                                               const StaticEquilibriumOptions& options) {
  if (freeQ.size() != freeU.size()) throw Error("static equilibrium: free q and u lists differ in length");
  const Eigen::Index n = static_cast<Eigen::Index>(freeQ.size());
  StaticEquilibriumReport report;
  state.updU() = 0;
  if (n == 0) return report;
  const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
  const Evaluator ev{system, freeQ, freeU, onPositionsChanged};
  Eigen::VectorXd q(n);
  for (Eigen::Index i = 0; i < n; ++i) q[i] = state.getQ()[freeQ[static_cast<std::size_t>(i)]];
  ev.setQ(state, q);
  system.realize(state, SimTK::Stage::Velocity);  // calcP and calcG need it
  Eigen::MatrixXd P = ev.constraintJacobian(state);
  const Eigen::Index m = P.rows();
  {
    SimTK::Matrix G;
    matter.calcG(state, G);
    if (G.nrow() != m)
      throw Error("static equilibrium: only holonomic constraints may be enabled (found " + std::to_string(G.nrow() - m) +
                  " velocity or acceleration constraint equations)");
  }
  // Force equations r_f(q) + P_f(q)^T lambda, with P^T lambda from one operator call.
  const auto forceEquations = [&](SimTK::State& s, const Eigen::VectorXd& l) {
    Eigen::VectorXd f = ev.forceResidual(s);
    if (m == 0) return f;
    SimTK::Vector lambda(static_cast<int>(m)), gtl;
    for (Eigen::Index j = 0; j < m; ++j) lambda[static_cast<int>(j)] = l[j];
    matter.multiplyByGTranspose(s, lambda, gtl);
    for (Eigen::Index i = 0; i < n; ++i) f[i] += gtl[freeU[static_cast<std::size_t>(i)]];
    return f;
  };
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(m);
  // Start with the multipliers that balance as much of the force as the constraints can.
  if (m > 0) lambda = P.transpose().completeOrthogonalDecomposition().solve(-ev.forceResidual(state));
  const auto residual = [&](SimTK::State& s, const Eigen::VectorXd& l) {
    Eigen::VectorXd R(n + m);
    R.head(n) = forceEquations(s, l);
    R.tail(m) = ev.constraintError(s);
    return R;
  };
  Eigen::VectorXd R = residual(state, lambda);
  auto converged = [&](const Eigen::VectorXd& Rv) {
    return Rv.head(n).lpNorm<Eigen::Infinity>() <= options.forceTolerance_Nm &&
           (m == 0 || Rv.tail(m).lpNorm<Eigen::Infinity>() <= options.constraintTolerance);
  };
  const double h = options.differenceStep_rad;
  while (!converged(R)) {
    if (report.iterations >= options.maxIterations) {
      std::ostringstream msg;
      msg << "static equilibrium: no convergence in " << options.maxIterations << " Newton iterations (force residual "
          << R.head(n).lpNorm<Eigen::Infinity>() << " N m, constraint error "
          << (m ? R.tail(m).lpNorm<Eigen::Infinity>() : 0.0) << ")";
      throw Error(msg.str());
    }
    ++report.iterations;
    // Jacobian of the force equations at fixed lambda (it includes the constraints' geometric
    // stiffness through P_f(q)^T lambda), by central differences; the constraint rows are P_f.
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n + m, n + m);
    for (Eigen::Index i = 0; i < n; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      ev.setQ(state, qp);
      const Eigen::VectorXd fp = forceEquations(state, lambda);
      ev.setQ(state, qm);
      const Eigen::VectorXd fm = forceEquations(state, lambda);
      J.block(0, i, n, 1) = (fp - fm) / (2 * h);
    }
    J.block(0, n, n, m) = P.transpose();
    J.block(n, 0, m, n) = P;  // dqErr/dq = P for q = u coordinates
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(J);
    if (lu.rank() < J.rows())
      throw Error("static equilibrium: singular Newton matrix (rank " + std::to_string(lu.rank()) + " of " +
                  std::to_string(J.rows()) + "): redundant constraints, or a free coordinate with no stiffness");
    const Eigen::VectorXd step = lu.solve(-R);
    // Backtracking on |R|: halve the step until the residual decreases.
    double alpha = 1.0;
    Eigen::VectorXd qNew, lNew, RNew;
    bool decreased = false;
    for (int k = 0; k < 20 && !decreased; ++k, alpha /= 2) {
      qNew = q + alpha * step.head(n);
      lNew = lambda + alpha * step.tail(m);
      ev.setQ(state, qNew);
      RNew = residual(state, lNew);
      decreased = RNew.norm() < R.norm() || converged(RNew);
    }
    if (!decreased) {
      std::ostringstream msg;
      msg << "static equilibrium: the Newton step does not reduce the residual (force residual "
          << R.head(n).lpNorm<Eigen::Infinity>() << " N m after " << report.iterations << " iterations)";
      throw Error(msg.str());
    }
    q = qNew;
    lambda = lNew;
    R = RNew;
    ev.setQ(state, q);
    system.realize(state, SimTK::Stage::Velocity);
    P = ev.constraintJacobian(state);
  }
  ev.setQ(state, q);
  system.realize(state, SimTK::Stage::Position);
  report.maxForceResidual_Nm = R.head(n).lpNorm<Eigen::Infinity>();
  report.maxConstraintError = m ? R.tail(m).lpNorm<Eigen::Infinity>() : 0.0;
  return report;
}

}  // namespace emusim
