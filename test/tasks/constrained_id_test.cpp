// ConstrainedInverseDynamicsSolver on closed-form cases: two actuated "arms" (sliders along x)
// welded to one unactuated free body that accelerates along x. Whatever the arms' masses, the
// split rule (least sum of squared joint torques, no force left on the free body) gives each arm
// half of the whole system's effective force: tau_1 = tau_2 = ((m1 + m2 + M) a - f) / 2, where f
// is an applied load along the sliders.
#include "emusim/tasks/ConstrainedInverseDynamicsSolver.h"

#include <catch2/catch.hpp>

using namespace emusim;

namespace {

struct TwoArmGrasp {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Slider arm1, arm2;
  SimTK::MobilizedBody::Free object;
  SimTK::State state;

  TwoArmGrasp(double m1, double m2, double M) {
    const SimTK::Body::Rigid b1(SimTK::MassProperties(m1, SimTK::Vec3(0), SimTK::UnitInertia(0.01) * m1));
    const SimTK::Body::Rigid b2(SimTK::MassProperties(m2, SimTK::Vec3(0), SimTK::UnitInertia(0.01) * m2));
    const SimTK::Body::Rigid bo(SimTK::MassProperties(M, SimTK::Vec3(0), SimTK::UnitInertia(0.1) * M));
    arm1 = SimTK::MobilizedBody::Slider(matter.updGround(), SimTK::Transform(SimTK::Vec3(0, 0.5, 0)), b1, SimTK::Transform());
    arm2 = SimTK::MobilizedBody::Slider(matter.updGround(), SimTK::Transform(SimTK::Vec3(0, -0.5, 0)), b2, SimTK::Transform());
    object = SimTK::MobilizedBody::Free(matter.updGround(), SimTK::Transform(), bo, SimTK::Transform());
    SimTK::Constraint::Weld(arm1, SimTK::Transform(), object, SimTK::Transform(SimTK::Vec3(0, 0.5, 0)));
    SimTK::Constraint::Weld(arm2, SimTK::Transform(), object, SimTK::Transform(SimTK::Vec3(0, -0.5, 0)));
    system.realizeTopology();
    state = system.getDefaultState();
    system.realize(state, SimTK::Stage::Dynamics);
  }
  // Every mobility accelerating along x at a: the sliders' u and the free body's x translation.
  SimTK::Vector udot(double a) const {
    SimTK::Vector ud(state.getNU(), 0.0);
    ud[arm1.getFirstUIndex(state)] = a;
    ud[arm2.getFirstUIndex(state)] = a;
    ud[object.getFirstUIndex(state) + 3] = a;  // Free: u = (angular velocity, linear velocity)
    return ud;
  }
};

}  // namespace

TEST_CASE("Constrained inverse dynamics splits a two-arm grasp equally, whatever the arms' masses") {
  const double m1 = 2.0, m2 = 7.0, M = 40.0, a = 0.3;
  TwoArmGrasp g(m1, m2, M);
  const ConstrainedInverseDynamicsSolver solver(g.matter, {g.arm1.getFirstUIndex(g.state), g.arm2.getFirstUIndex(g.state)});
  const SimTK::Vector noMobilityForce(g.state.getNU(), 0.0);
  const SimTK::Vector_<SimTK::SpatialVec> noBodyForce(g.matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  const auto s = solver.solve(g.state, noMobilityForce, noBodyForce, g.udot(a));
  REQUIRE(s.tau.size() == 2);
  // Tolerance: a 25-equation least-squares solve in double precision on O(10) N values.
  CHECK(s.tau[0] == Approx((m1 + m2 + M) * a / 2).epsilon(1e-12));
  CHECK(s.tau[1] == Approx((m1 + m2 + M) * a / 2).epsilon(1e-12));
  CHECK(s.unactuatedResidual < 1e-12);

  SECTION("an applied load on one slider is shared too") {
    SimTK::Vector load(g.state.getNU(), 0.0);
    load[g.arm1.getFirstUIndex(g.state)] = 5.0;  // N, along +x
    const auto l = solver.solve(g.state, load, noBodyForce, g.udot(a));
    CHECK(l.tau[0] == Approx(((m1 + m2 + M) * a - 5.0) / 2).epsilon(1e-12));
    CHECK(l.tau[1] == Approx(((m1 + m2 + M) * a - 5.0) / 2).epsilon(1e-12));
  }
  SECTION("with one arm actuated it carries everything (a unique solution)") {
    const ConstrainedInverseDynamicsSolver one(g.matter, {g.arm1.getFirstUIndex(g.state)});
    const auto o = one.solve(g.state, noMobilityForce, noBodyForce, g.udot(a));
    REQUIRE(o.tau.size() == 1);
    CHECK(o.tau[0] == Approx((m1 + m2 + M) * a).epsilon(1e-12));
    CHECK(o.unactuatedResidual < 1e-12);
  }
  SECTION("bad actuated sets are rejected") {
    CHECK_THROWS(ConstrainedInverseDynamicsSolver(g.matter, {SimTK::UIndex(999)}));
    CHECK_THROWS(ConstrainedInverseDynamicsSolver(g.matter, {g.arm1.getFirstUIndex(g.state), g.arm1.getFirstUIndex(g.state)}));
  }
}
