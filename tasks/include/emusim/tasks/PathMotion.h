#pragma once
// A Free mobilizer's prescribed motion: translation along a PayloadPath from its start,
// orientation held (quaternion identity).
#include "emusim/tasks/PayloadPath.h"

#include <Simbody.h>

namespace emusim {

class PathMotion : public SimTK::Motion::Custom::Implementation {
public:
  explicit PathMotion(PayloadPath path) : path_(std::move(path)) {}
  Implementation* clone() const override { return new PathMotion(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    fill(nq, q, path_.displacement_G(s.getTime()), 1.0);
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    fill(nq, q, path_.velocity_G(s.getTime()), 0.0);
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    fill(nq, q, path_.acceleration_G(s.getTime()), 0.0);
  }

private:
  // q = (quaternion w, x, y, z; translation x, y, z), or its derivatives (w term 0), for a Free
  // mobilizer with quaternions (nq = 7), Simbody's default; or (three Euler angles; translation)
  // (nq = 6) in a State that uses Euler angles, as the Assembler's own State does: there the
  // identity orientation is all angles 0 (writing w = 1 there rolled the payload by 1 rad).
  static void fill(int nq, SimTK::Real* q, const SimTK::Vec3& p, double w) {
    for (int i = 0; i < nq; ++i) q[i] = 0;
    if (nq == 7) q[0] = w;
    for (int i = 0; i < 3; ++i) q[nq - 3 + i] = p[i];
  }
  PayloadPath path_;
};

}  // namespace emusim
