#pragma once
// The Everett function E(a, b) of a suit joint on a < = grid over the triangle
// min <= b <= a <= max (thesis Figure 4.2's f(alpha, beta); eq. 3.4):
//   E(a_r, b) = (torque on the increasing branch at a_r - torque on the reversal curve
//               from a_r at b) / 2.
// Cells have precomputed polynomial coefficients (eq. 3.15) and are found in O(1) from the
// uniform node spacing. Immutable once built; share it between joints and threads.
#include "emusim/suitmodel/SurfaceOptions.h"
#include "emusim/suitmodel/TransitionFamily.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace emusim {

class EverettSurface {
public:
  // Samples the family on the node grid (between reversal curves, E is interpolated linearly
  // in the reversal angle, anchored at E = 0 on the diagonal), checks the validity rule and
  // builds the cells. Throws emusim::Error naming the first offending cell if the family
  // violates the rule: every square cell's mixed difference
  //   E(a1, b1) - E(a1, b0) - E(a0, b1) + E(a0, b0) >= 0
  // (the thesis's mu >= 0, eq. 3.11, in its mirrored half-plane; it is what makes every
  // minor loop clockwise, hence passive), E >= 0 (reversal curves inside the loop), and both
  // major branches rising (so every leg is monotone). These guarantee passivity and monotone
  // legs for the Bilinear cells; SmoothMonotone cells keep the node values and monotonicity
  // along grid lines but NOT the sign of the mixed derivative inside a cell, so they can make
  // small minor loops non-passive (see SurfaceOptions).
  static EverettSurface fromFamily(const TransitionFamily& family, const SurfaceOptions& options = {});

  // E(alpha, beta) in N m; arguments are clamped to [min, max]; alpha < beta gives
  // -E(beta, alpha) (antisymmetric extension, which the cells are built on).
  double everett_Nm(double alpha_rad, double beta_rad) const {
    const double a = std::clamp(alpha_rad, minAngle_rad_, maxAngle_rad_);
    const double b = std::clamp(beta_rad, minAngle_rad_, maxAngle_rad_);
    const std::size_t i = cellIndex(a), j = cellIndex(b);
    const double x = a - node_rad_[i], y = b - node_rad_[j];
    const std::size_t cell = i * cellsPerSide_ + j;
    if (smooth_) {
      const double* c = &coefficients_[cell * 16];
      const double r0 = c[0] + y * (c[1] + y * (c[2] + y * c[3]));
      const double r1 = c[4] + y * (c[5] + y * (c[6] + y * c[7]));
      const double r2 = c[8] + y * (c[9] + y * (c[10] + y * c[11]));
      const double r3 = c[12] + y * (c[13] + y * (c[14] + y * c[15]));
      return r0 + x * (r1 + x * (r2 + x * r3));
    }
    const double* c = &coefficients_[cell * 4];
    return c[0] + c[1] * x + c[2] * y + c[3] * x * y;
  }

  double minAngle_rad() const { return minAngle_rad_; }
  double maxAngle_rad() const { return maxAngle_rad_; }
  double negativeSaturation_Nm() const { return negativeSaturation_Nm_; }
  double positiveSaturation_Nm() const { return negativeSaturation_Nm_ + 2.0 * nodeValue_Nm(nodeCount() - 1, 0); }
  const std::string& name() const { return name_; }
  SurfaceInterpolation interpolation() const { return smooth_ ? SurfaceInterpolation::SmoothMonotone : SurfaceInterpolation::Bilinear; }

  std::size_t nodeCount() const { return node_rad_.size(); }
  const std::vector<double>& nodes_rad() const { return node_rad_; }
  // Node value E(node i, node j) of the antisymmetrically extended grid.
  double nodeValue_Nm(std::size_t i, std::size_t j) const { return value_Nm_[i * nodeCount() + j]; }
  // Smallest mixed difference over the square cells (>= 0 for a valid surface).
  double minMixedDifference_Nm() const { return minMixedDifference_Nm_; }

private:
  std::size_t cellIndex(double angle_rad) const {
    const auto k = static_cast<std::size_t>((angle_rad - minAngle_rad_) * inverseSpacing_);
    return std::min(k, cellsPerSide_ - 1);
  }
  void buildBilinearCells();
  void buildSmoothCells();

  std::string name_;
  double minAngle_rad_ = 0, maxAngle_rad_ = 0, inverseSpacing_ = 0, negativeSaturation_Nm_ = 0;
  double minMixedDifference_Nm_ = 0;
  std::size_t cellsPerSide_ = 0;
  bool smooth_ = false;
  std::vector<double> node_rad_;
  std::vector<double> value_Nm_;      // nodeCount^2, row = alpha node, column = beta node
  std::vector<double> coefficients_;  // per cell: 4 (bilinear) or 16 (bicubic, a_pq x^p y^q)
};

}  // namespace emusim
