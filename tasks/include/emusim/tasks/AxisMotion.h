#pragma once
// A one-coordinate mobilizer's prescribed motion (a slider's travel, a pin's angle): the
// component of a PayloadPath's displacement along an axis, so q(t) follows the same profiles
// (sinusoidal velocity, waypoints) as a payload's translation.
#include "emusim/tasks/PayloadPath.h"
#include "emusim/tasks/UnitDirection.h"

#include <Simbody.h>

namespace emusim {

class AxisMotion : public SimTK::Motion::Custom::Implementation {
public:
  AxisMotion(PayloadPath path, const SimTK::Vec3& axis) : path_(std::move(path)), axis_(unitDirection(axis, "motion axis")) {}
  Implementation* clone() const override { return new AxisMotion(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const SimTK::State& s, int, SimTK::Real* q) const override {
    q[0] = ~path_.displacement_G(s.getTime()) * axis_;
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int, SimTK::Real* q) const override {
    q[0] = ~path_.velocity_G(s.getTime()) * axis_;
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int, SimTK::Real* q) const override {
    q[0] = ~path_.acceleration_G(s.getTime()) * axis_;
  }

private:
  PayloadPath path_;
  SimTK::Vec3 axis_;
};

}  // namespace emusim
