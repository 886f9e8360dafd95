#include "emusim/foundation/Error.h"
#include "emusim/suitmodel/PreisachModel.h"
#include "test_support.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

using namespace emusim;
using emusim::test::rad;
using Catch::Matchers::Contains;

namespace {

// Torques met along a monotone move from the history's input to `to_rad` in `n` steps.
std::vector<double> leg(const PreisachModel& m, PreisachHistory& h, double to_rad, int n, std::vector<double>* angles = nullptr) {
  const double from = h.input_rad();
  std::vector<double> torques;
  for (int k = 1; k <= n; ++k) {
    const double a = from + (to_rad - from) * k / n;
    torques.push_back(m.advance(h, a));
    if (angles) angles->push_back(a);
  }
  return torques;
}

// Work done on the suit, integral of f dtheta, along a sampled path (trapezoid).
double work_J(const std::vector<double>& angle, const std::vector<double>& torque) {
  double w = 0;
  for (std::size_t k = 1; k < angle.size(); ++k) w += 0.5 * (torque[k] + torque[k - 1]) * (angle[k] - angle[k - 1]);
  return w;
}

const SurfaceInterpolation kBoth[] = {SurfaceInterpolation::Bilinear, SurfaceInterpolation::SmoothMonotone};

}  // namespace

TEST_CASE("Major-loop fidelity: up ramp on the increasing branch, down ramp on the decreasing") {
  for (const char* joint : {"elbow", "shoulder", "knee"}) {
    const MajorLoop loop = MajorLoop::fromCsvFile(test::shippedLoop(joint));
    // 1-degree nodes contain every tabulated angle (multiples of 5 deg): exact to round-off.
    for (double spacing : {1.0, 2.0}) {
      const PreisachModel m = test::modelFor(joint, SurfaceInterpolation::Bilinear, spacing);
      PreisachHistory up = m.makeHistory(InitialBranch::Ascending, loop.minAngle_rad());
      PreisachHistory down = m.makeHistory(InitialBranch::Descending, loop.maxAngle_rad());
      const auto& a = loop.angles_rad();
      // Between nodes the model's branch is the chord of the cubic branch: error at most
      // h^2/8 * max|f''|, with max|f''| measured on the interpolants here. 1-degree nodes
      // contain every tabulated angle (multiples of 5 deg): exact to round-off.
      double curvature = 0;
      const double d = 1e-4;
      for (double t = loop.minAngle_rad() + d; t < loop.maxAngle_rad() - d; t += d / 3) {
        curvature = std::max(curvature, std::abs((loop.increasingTorque_Nm(t + d) - 2 * loop.increasingTorque_Nm(t) +
                                                  loop.increasingTorque_Nm(t - d)) / (d * d)));
        curvature = std::max(curvature, std::abs((loop.decreasingTorque_Nm(t + d) - 2 * loop.decreasingTorque_Nm(t) +
                                                  loop.decreasingTorque_Nm(t - d)) / (d * d)));
      }
      const double h = spacing * kRadPerDeg;
      const double tol = spacing == 1.0 ? 1e-12 : 1.05 * h * h / 8 * curvature;
      for (std::size_t i = 0; i < a.size(); ++i) {
        const std::size_t r = a.size() - 1 - i;
        INFO(joint << " spacing " << spacing << " up at " << a[i] * kDegPerRad << ", down at " << a[r] * kDegPerRad
                   << ", tol " << tol);
        CHECK(m.advance(up, a[i]) == Approx(loop.increasingTorques_Nm()[i]).margin(tol));
        CHECK(m.advance(down, a[r]) == Approx(loop.decreasingTorques_Nm()[r]).margin(tol));
      }
    }
  }
}

TEST_CASE("Orientation: rising legs lie above falling legs (clockwise loops)") {
  const PreisachModel m = test::modelFor("elbow");
  PreisachHistory h = m.makeHistory(InitialBranch::Ascending, rad(45));
  std::vector<double> upAngles, downAngles;
  const auto upT = leg(m, h, rad(74), 290, &upAngles);
  const auto downT = leg(m, h, rad(45), 290, &downAngles);
  for (std::size_t k = 0; k + 1 < upT.size(); ++k) {  // same angles, reversed order
    CHECK(upT[k] >= downT[downT.size() - 2 - k] - 1e-12);
  }
  CHECK(upT[100] - downT[downT.size() - 102] > 0.5);  // a real loop, not a line
}

TEST_CASE("Wiping-out: passing a previous maximum erases every dominated extremum") {
  for (SurfaceInterpolation interp : kBoth) {
    const PreisachModel m = test::modelFor("elbow", interp);
    PreisachHistory h = m.makeHistory(InitialBranch::Ascending, rad(35));
    m.advance(h, rad(74));
    m.advance(h, rad(45));
    m.advance(h, rad(64));
    REQUIRE(h.size() == 3);  // min angle, 74, 45
    // Nest deeper: 60, 50, 58, 52.
    for (double a : {60.0, 50.0, 58.0, 52.0}) m.advance(h, rad(a));
    m.advance(h, rad(56));
    REQUIRE(h.size() == 7);
    const double beyond = m.advance(h, rad(80));
    CHECK(h.size() == 1);
    // Back on the major increasing branch, exactly where a fresh ascent would be.
    PreisachHistory fresh = m.makeHistory(InitialBranch::Ascending, rad(80));
    CHECK(beyond == Approx(m.torque_Nm(fresh, rad(80))).margin(1e-12));
    // Wiping at any depth on the way down too: from 80 down past 45 erases nothing older.
    m.advance(h, rad(60));
    m.advance(h, rad(70));
    m.advance(h, rad(30));
    CHECK(h.size() == 2);
  }
}

TEST_CASE("Return-point memory: closing a minor loop restores the torque and the path") {
  for (SurfaceInterpolation interp : kBoth) {
    const PreisachModel m = test::modelFor("knee", interp);
    PreisachHistory withLoop = m.makeHistory(InitialBranch::Ascending, rad(10));
    m.advance(withLoop, rad(90));
    const double atMin = [&] {
      m.advance(withLoop, rad(40));
      return m.torque_Nm(withLoop, rad(40));
    }();
    PreisachHistory without = withLoop;
    m.advance(withLoop, rad(70));
    m.advance(withLoop, rad(55));
    m.advance(withLoop, rad(65));
    const double back = m.advance(withLoop, rad(40));
    CHECK(back == Approx(atMin).margin(1e-12));
    // Continuing up from the return point: same path as if the minor loop never happened.
    m.advance(without, rad(40));
    for (double a : {50.0, 68.0, 75.0, 85.0}) CHECK(m.advance(withLoop, rad(a)) == Approx(m.advance(without, rad(a))).margin(1e-12));
  }
}

TEST_CASE("Congruency: minor loops between the same extrema are congruent whatever the history") {
  for (SurfaceInterpolation interp : kBoth) {
    const PreisachModel m = test::modelFor("shoulder", interp);
    PreisachHistory a = m.makeHistory(InitialBranch::Descending, rad(120));
    m.advance(a, rad(40));  // history A: came down from the maximum to 40
    PreisachHistory b = m.makeHistory(InitialBranch::Ascending, rad(0));
    m.advance(b, rad(95));  // history B: up to 95, then down to 40
    m.advance(b, rad(40));
    std::vector<double> la, lb;
    for (int cycle = 0; cycle < 2; ++cycle) {
      const auto ua = leg(m, a, rad(70), 60), ub = leg(m, b, rad(70), 60);
      const auto da = leg(m, a, rad(40), 60), db = leg(m, b, rad(40), 60);
      la.insert(la.end(), ua.begin(), ua.end());
      la.insert(la.end(), da.begin(), da.end());
      lb.insert(lb.end(), ub.begin(), ub.end());
      lb.insert(lb.end(), db.begin(), db.end());
    }
    const double offset = la.front() - lb.front();
    CHECK(std::abs(offset) > 0.1);  // the histories really differ
    for (std::size_t k = 0; k < la.size(); ++k) CHECK(la[k] - lb[k] == Approx(offset).margin(1e-12));
  }
}

TEST_CASE("Monotone legs under random histories") {
  std::mt19937 rng(20261214);
  for (SurfaceInterpolation interp : kBoth) {
    const PreisachModel m = test::modelFor("elbow", interp);
    std::uniform_real_distribution<double> angle(rad(-5), rad(120));  // includes saturation
    PreisachHistory h = m.makeHistory(InitialBranch::Ascending, rad(30));
    for (int n = 0; n < 200; ++n) {
      const double target = angle(rng);
      const bool up = target > h.input_rad();
      const auto t = leg(m, h, target, 50);
      for (std::size_t k = 1; k < t.size(); ++k) {
        if (up) CHECK(t[k] >= t[k - 1] - 1e-12);
        else CHECK(t[k] <= t[k - 1] + 1e-12);
      }
    }
  }
}

TEST_CASE("Passivity: closed cycles absorb energy, and the major cycle absorbs the loop area") {
  std::mt19937 rng(7);
  for (SurfaceInterpolation interp : kBoth) {
    const PreisachModel m = test::modelFor("elbow", interp);
    std::uniform_real_distribution<double> angle(rad(0), rad(115));
    PreisachHistory h = m.makeHistory(InitialBranch::Ascending, rad(20));
    m.advance(h, rad(100));
    m.advance(h, rad(10));
    for (int n = 0; n < 100; ++n) {
      double lo = angle(rng), hi = angle(rng);
      if (lo > hi) std::swap(lo, hi);
      std::vector<double> a{h.input_rad()}, t{m.torque_Nm(h, h.input_rad())};
      auto appendLeg = [&](double to) {
        std::vector<double> aa;
        const auto tt = leg(m, h, to, 400, &aa);
        a.insert(a.end(), aa.begin(), aa.end());
        t.insert(t.end(), tt.begin(), tt.end());
      };
      appendLeg(lo);
      const std::size_t start = a.size() - 1;
      appendLeg(hi);
      appendLeg(lo);  // closed cycle lo -> hi -> lo
      const std::vector<double> ca(a.begin() + start, a.end()), ct(t.begin() + start, t.end());
      CHECK(work_J(ca, ct) >= -1e-9);  // trapezoid round-off on a clockwise loop
    }
    // Major cycle: min -> max -> min, starting saturated.
    PreisachHistory major = m.makeHistory(InitialBranch::Ascending, rad(0));
    std::vector<double> a{0.0}, t{m.torque_Nm(major, 0.0)};
    for (double to : {rad(115), rad(0)}) {
      std::vector<double> aa;
      const auto tt = leg(m, major, to, 23000, &aa);
      a.insert(a.end(), aa.begin(), aa.end());
      t.insert(t.end(), tt.begin(), tt.end());
    }
    const double area = MajorLoop::fromCsvFile(test::shippedLoop("elbow")).loopArea_J();
    // The model's branches are the 2-degree node interpolation of the cubic branches:
    // relative area error ~ h^2/12 * int|f''| / area < 1e-3 here.
    CHECK(work_J(a, t) == Approx(area).epsilon(1e-3));
  }
}

TEST_CASE("Saturation outside the data range, without extrapolation") {
  const PreisachModel m = test::modelFor("elbow");
  PreisachHistory h = m.makeHistory(InitialBranch::Ascending, rad(50));
  m.advance(h, rad(70));
  m.advance(h, rad(60));
  CHECK(m.advance(h, rad(130)) == Approx(15.0).margin(1e-12));
  CHECK(h.size() == 1);
  CHECK(m.torque_Nm(h, rad(500)) == Approx(15.0).margin(1e-12));
  CHECK(m.advance(h, rad(-40)) == Approx(-2.0).margin(1e-12));
  CHECK(h.size() == 1);
  CHECK(m.advance(h, rad(-80)) == Approx(-2.0).margin(1e-12));
}

TEST_CASE("Reversal tolerance: chatter below it records nothing, a real reversal does") {
  HistoryOptions o;
  o.reversalTolerance_rad = 1e-6;
  const PreisachModel m = test::modelFor("elbow", SurfaceInterpolation::Bilinear, 2.0, o);
  PreisachHistory h = m.makeHistory(InitialBranch::Ascending, rad(30));
  m.advance(h, rad(50));
  m.advance(h, rad(40));
  REQUIRE(h.size() == 2);  // min angle and the maximum at 50; falling at 40
  const double base = rad(40);
  for (int k = 0; k < 100; ++k) {  // +-0.5e-6 rad chatter around the minimum at 40 deg
    m.advance(h, base + 0.5e-6);
    m.advance(h, base);
  }
  CHECK(h.size() <= 3);
  const double t = m.advance(h, rad(45));
  // Chatter erased the minimum at most once; the torque then jumps by no more than
  // 2 E(min + tol, min), ~ tol * slope ~ 1e-5 N m.
  PreisachHistory clean = m.makeHistory(InitialBranch::Ascending, rad(30));
  m.advance(clean, rad(50));
  m.advance(clean, rad(40));
  CHECK(t == Approx(m.advance(clean, rad(45))).margin(1e-4));
  m.advance(h, rad(45) - 2e-6);  // twice the tolerance: recorded
  CHECK(h.size() == 4);
}

TEST_CASE("History bound: endless nesting stays within capacity with finite torque") {
  HistoryOptions o;
  o.capacity = 16;
  const PreisachModel m = test::modelFor("elbow", SurfaceInterpolation::Bilinear, 2.0, o);
  PreisachHistory h = m.makeHistory(InitialBranch::Ascending, rad(10));
  double lo = rad(10), hi = rad(110);
  for (int cycle = 0; cycle < 1000; ++cycle) {  // every cycle nests inside the previous one
    hi -= 0.04 * kRadPerDeg;
    lo += 0.04 * kRadPerDeg;
    const double t1 = m.advance(h, hi), t2 = m.advance(h, lo);
    REQUIRE(std::isfinite(t1));
    REQUIRE(std::isfinite(t2));
    REQUIRE(h.size() <= 16);
  }
  CHECK(h.size() >= 15);
  // 1000 cycles of small oscillation between fixed extrema do not grow the history at all.
  PreisachHistory osc = m.makeHistory(InitialBranch::Ascending, rad(60));
  std::size_t largest = 0;
  for (int cycle = 0; cycle < 1000; ++cycle) {
    m.advance(osc, rad(62));  // reaching the previous maximum wipes the pair out
    largest = std::max(largest, osc.size());
    m.advance(osc, rad(58));
    largest = std::max(largest, osc.size());
  }
  CHECK(largest == 2);  // [min angle, 62] on every falling leg, [min angle] on every rising one
  CHECK(osc.size() == 2);
  CHECK_THROWS_WITH(PreisachModel(m.sharedSurface(), HistoryOptions{1e-6, 2}), Contains("capacity"));
}

TEST_CASE("Determinism, copies and bad angles") {
  const PreisachModel m = test::modelFor("knee", SurfaceInterpolation::SmoothMonotone);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(rad(0), rad(110));
  std::vector<double> path(500);
  for (double& a : path) a = angle(rng);
  auto run = [&](PreisachHistory h, std::size_t from) {
    std::vector<double> out;
    for (std::size_t k = from; k < path.size(); ++k) out.push_back(m.advance(h, path[k]));
    return out;
  };
  const PreisachHistory start = m.makeHistory(InitialBranch::Ascending, path[0]);
  CHECK(run(start, 0) == run(start, 0));  // bitwise identical
  PreisachHistory mid = start;
  for (std::size_t k = 0; k < 250; ++k) m.advance(mid, path[k]);
  PreisachHistory copy = mid;
  CHECK(copy == mid);
  CHECK(run(copy, 250) == run(mid, 250));
  CHECK_THROWS_AS(m.advance(mid, std::nan("")), Error);
  CHECK_THROWS_AS(m.makeHistory(InitialBranch::Ascending, INFINITY), Error);
}
