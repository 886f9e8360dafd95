#include "BranchFit.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace emusim::detail {

std::vector<NodeFit> localLinearFit(const BranchSamples& s, const std::vector<double>& node_rad, double halfWidth_rad) {
  // Sort once, then each node's window is a binary-searched range.
  std::vector<std::size_t> order(s.angle_rad.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.angle_rad[a] < s.angle_rad[b]; });
  std::vector<double> x(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) x[k] = s.angle_rad[order[k]];
  std::vector<NodeFit> fits(node_rad.size());
  for (std::size_t n = 0; n < node_rad.size(); ++n) {
    const double c = node_rad[n];
    const auto first = std::lower_bound(x.begin(), x.end(), c - halfWidth_rad) - x.begin();
    const auto last = std::upper_bound(x.begin(), x.end(), c + halfWidth_rad) - x.begin();
    double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (auto k = first; k < last; ++k) {
      const double d = x[static_cast<std::size_t>(k)] - c;
      const double w = std::max(0.0, 1.0 - std::abs(d) / halfWidth_rad);
      const double y = s.torque_Nm[order[static_cast<std::size_t>(k)]];
      sw += w, sx += w * d, sy += w * y, sxx += w * d * d, sxy += w * d * y;
    }
    const double det = sw * sxx - sx * sx;
    // det > 0 needs two distinct angles with weight; relative to the window it rules out a
    // fit from one angle only (round-off of equal angles).
    if (!(sw > 0) || !(det > 1e-12 * sw * sw * halfWidth_rad * halfWidth_rad)) continue;
    fits[n].value_Nm = (sxx * sy - sx * sxy) / det;  // intercept of y = a + b d
    fits[n].weight = sw;
    fits[n].samples = static_cast<std::size_t>(last - first);
  }
  return fits;
}

std::vector<double> isotonicNonDecreasing(const std::vector<double>& value, const std::vector<double>& weight) {
  struct Block { double mean, weight; std::size_t count; };
  std::vector<Block> blocks;
  for (std::size_t i = 0; i < value.size(); ++i) {
    blocks.push_back({value[i], weight[i], 1});
    while (blocks.size() >= 2 && blocks[blocks.size() - 2].mean > blocks.back().mean) {
      const Block b = blocks.back();
      blocks.pop_back();
      Block& a = blocks.back();
      const double w = a.weight + b.weight;
      a.mean = w > 0 ? (a.mean * a.weight + b.mean * b.weight) / w : 0.5 * (a.mean + b.mean);
      a.weight = w;
      a.count += b.count;
    }
  }
  std::vector<double> out;
  for (const Block& b : blocks) out.insert(out.end(), b.count, b.mean);
  return out;
}

double residualRms_Nm(const BranchSamples& s, const std::vector<double>& node_rad, const std::vector<double>& node_Nm) {
  double sum = 0;
  for (std::size_t k = 0; k < s.angle_rad.size(); ++k) {
    const double a = std::clamp(s.angle_rad[k], node_rad.front(), node_rad.back());
    std::size_t i = static_cast<std::size_t>(std::upper_bound(node_rad.begin(), node_rad.end(), a) - node_rad.begin());
    i = std::clamp<std::size_t>(i, 1, node_rad.size() - 1);
    const double t = (a - node_rad[i - 1]) / (node_rad[i] - node_rad[i - 1]);
    const double r = s.torque_Nm[k] - (node_Nm[i - 1] + t * (node_Nm[i] - node_Nm[i - 1]));
    sum += r * r;
  }
  return s.angle_rad.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(s.angle_rad.size()));
}

}  // namespace emusim::detail
