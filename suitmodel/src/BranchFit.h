#pragma once
// Internal helpers of the identification: noisy samples of one branch averaged onto grid nodes,
// and the isotonic (pool-adjacent-violators) projection that makes a sequence monotone.
#include <cstddef>
#include <vector>

namespace emusim::detail {

// Samples of one branch (angle rad, torque N m), in any order.
struct BranchSamples {
  std::vector<double> angle_rad, torque_Nm;
  void add(double angle, double torque) {
    angle_rad.push_back(angle);
    torque_Nm.push_back(torque);
  }
};

struct NodeFit {
  double value_Nm = 0;      // fitted torque at the node
  double weight = 0;        // sum of the triangular weights used (0: no sample in the window)
  std::size_t samples = 0;  // samples inside the window
};

// Weighted local linear least-squares fit of the samples within halfWidth_rad of each node,
// weights 1 - |d| / halfWidth (triangular), evaluated at the node. A one-sided window (at the
// ends of the range) still gives an unbiased value for a locally linear branch, which a plain
// bin mean would not. Nodes with fewer than 2 distinct angles get samples = 0.
std::vector<NodeFit> localLinearFit(const BranchSamples& samples, const std::vector<double>& node_rad,
                                    double halfWidth_rad);

// Weighted least-squares non-decreasing sequence closest to `value` (pool adjacent violators).
std::vector<double> isotonicNonDecreasing(const std::vector<double>& value, const std::vector<double>& weight);

// Root mean square of the residuals of the samples about the piecewise-linear curve through
// the nodes (an estimate of the torque noise on this branch).
double residualRms_Nm(const BranchSamples& samples, const std::vector<double>& node_rad,
                      const std::vector<double>& node_Nm);

}  // namespace emusim::detail
