// Independent cross-checks of PreisachModel: (1) a brute-force grid of relay operators built
// from the same Everett node values, each relay simulated on its own (no turning-point
// formula, no history stack, no wiping logic); (2) a model identified from given reversal
// curves reproduces those curves.
#include "emusim/suitmodel/PreisachModel.h"
#include "emusim/foundation/NumberFormat.h"
#include "test_support.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

using namespace emusim;

namespace {

// Relay (p, q), q < p: switches on when the input reaches node p, off when it falls to
// node q. Weight W(p, q) = mixed difference of E, so that the sum of the weights of the
// relays with p <= P and q >= Q telescopes to E(node P, node Q).
class RelayGrid {
public:
  RelayGrid(const EverettSurface& s, bool allOn) : n_(s.nodeCount()), s_(s) {
    auto E = [&](std::size_t i, std::size_t j) { return i <= j ? 0.0 : s.nodeValue_Nm(i, j); };
    weight_.assign(n_ * n_, 0.0);
    on_.assign(n_ * n_, allOn);
    for (std::size_t p = 1; p < n_; ++p)
      for (std::size_t q = 0; q < p; ++q)
        weight_[p * n_ + q] = E(p, q) - E(p - 1, q) - E(p, q + 1) + E(p - 1, q + 1);
  }
  // Moves the input one node at a time to node k (every relay sees every node passed).
  void moveTo(std::size_t k) {
    while (node_ != k) {
      node_ += node_ < k ? 1 : -1;
      for (std::size_t p = 1; p < n_; ++p)
        for (std::size_t q = 0; q < p; ++q) {
          if (node_ >= p) on_[p * n_ + q] = true;
          if (node_ <= q) on_[p * n_ + q] = false;
        }
    }
  }
  void setNode(std::size_t k) { node_ = k; }
  double torque_Nm() const {
    double sum = 0;
    for (std::size_t r = 0; r < weight_.size(); ++r)
      if (on_[r]) sum += weight_[r];
    return s_.negativeSaturation_Nm() + 2.0 * sum;
  }

private:
  std::size_t n_, node_ = 0;
  const EverettSurface& s_;
  std::vector<double> weight_;
  std::vector<bool> on_;
};

}  // namespace

TEST_CASE("Everett evaluation agrees with a brute-force relay grid on random node paths") {
  std::mt19937 rng(1234);
  for (const char* joint : {"elbow", "shoulder", "knee"}) {
    const PreisachModel m = test::modelFor(joint, SurfaceInterpolation::Bilinear, 2.0);
    const EverettSurface& s = m.surface();
    const std::size_t n = s.nodeCount();
    for (bool descending : {false, true}) {
      // Ascending start = came up from the minimum (all relays off, input at node 0, then up);
      // descending start = came down from the maximum (all relays on, input at the last node).
      RelayGrid relays(s, descending);
      std::size_t node = descending ? n - 1 : 0;
      relays.setNode(node);
      PreisachHistory h = m.makeHistory(descending ? InitialBranch::Descending : InitialBranch::Ascending,
                                        s.nodes_rad()[node]);
      std::uniform_int_distribution<std::size_t> pick(0, n - 1);
      double maxError = 0;
      for (int step = 0; step < 300; ++step) {
        // Mostly short moves (deep nesting), sometimes long ones (wiping-out, saturation).
        std::size_t target = pick(rng);
        if (step % 5 != 0) target = (node + target % 7 + n - 3) % n;
        relays.moveTo(target);
        node = target;
        const double model = m.advance(h, s.nodes_rad()[node]);
        maxError = std::max(maxError, std::abs(model - relays.torque_Nm()));
      }
      INFO(joint << (descending ? " descending" : " ascending"));
      CHECK(maxError < 1e-10);  // sums of ~1700 weights of ~1e-3 N m: round-off ~1e-13
    }
  }
}

TEST_CASE("A model identified from given reversal curves reproduces those curves") {
  // Synthetic lab data: 7 curves every 15 deg over 0..105 deg, sampled every 3 deg,
  // from an analytic clockwise family (cubic power law between two rising branches).
  const auto inc = [](double d) { return -3.0 + 0.02 * d + 0.0012 * d * d; };
  const auto dec = [](double d) { return -3.0 + 0.01 * d + 0.0009 * d * d + 0.0 * d; };
  const double hi = 105.0;
  const auto width = [&](double d) { return (inc(d) - dec(d)) * (hi - d) / hi + 0.0; };
  std::string csv = "# synthetic first-order reversal curves (test fixture)\nreversal_angle_deg,angle_deg,torque_Nm\n";
  for (int r = 15; r <= 105; r += 15)
    for (int b = 0; b <= r; b += 3) {
      const double top = dec(r) + width(r);
      const double t = b == r ? top : dec(b) + width(r) * std::pow(double(b) / r, 3);
      csv += std::to_string(r) + "," + std::to_string(b) + "," + emusim::formatFullPrecision(t) + "\n";
    }
  test::TempFile f("forcs.csv", csv);
  SurfaceOptions o;
  o.nodeSpacing_deg = 3.0;
  const PreisachModel m = PreisachModel::fromReversalCurveFile(f.path(), o);
  const TransitionFamily family = TransitionFamily::fromCsvFile(f.path());
  REQUIRE(family.curves().size() == 7);
  for (const ReversalCurve& c : family.curves()) {
    PreisachHistory h = m.makeHistory(InitialBranch::Ascending, 0.0);
    m.advance(h, c.reversal_rad);  // up the increasing branch to the reversal angle
    for (std::size_t j = c.angle_rad.size(); j-- > 0;) {
      INFO("curve " << c.reversal_rad * kDegPerRad << " at " << c.angle_rad[j] * kDegPerRad);
      // Curves and samples sit on surface nodes: exact up to round-off.
      CHECK(m.advance(h, c.angle_rad[j]) == Approx(c.torque_Nm[j]).margin(1e-12));
    }
  }
}
