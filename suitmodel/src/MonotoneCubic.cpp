#include "emusim/suitmodel/MonotoneCubic.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace emusim {
namespace {
double sign(double v) { return (v > 0) - (v < 0); }
}  // namespace

MonotoneCubic::MonotoneCubic(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  assert(x_.size() == y_.size() && x_.size() >= 2);
  slope_ = shapePreservingSlopes(x_, y_);
}

std::vector<double> MonotoneCubic::shapePreservingSlopes(const std::vector<double>& x,
                                                         const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> d(n, 0.0);
  std::vector<double> h(n - 1), delta(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    h[k] = x[k + 1] - x[k];
    delta[k] = (y[k + 1] - y[k]) / h[k];
  }
  if (n == 2) {
    d[0] = d[1] = delta[0];
    return d;
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    // A local extremum of the data (or a flat piece) gets a zero slope: no overshoot.
    if (delta[k - 1] * delta[k] <= 0.0) continue;
    const double w1 = 2.0 * h[k] + h[k - 1];
    const double w2 = h[k] + 2.0 * h[k - 1];
    d[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
  }
  // One-sided three-point end slopes, limited so the end intervals stay monotone.
  auto endSlope = [](double h0, double h1, double d0, double d1) {
    double s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (sign(s) != sign(d0)) s = 0.0;
    else if (sign(d0) != sign(d1) && std::abs(s) > std::abs(3.0 * d0)) s = 3.0 * d0;
    return s;
  };
  d[0] = endSlope(h[0], h[1], delta[0], delta[1]);
  d[n - 1] = endSlope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
  return d;
}

std::size_t MonotoneCubic::interval(double t) const {
  const auto it = std::upper_bound(x_.begin(), x_.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - x_.begin());
  return std::min<std::size_t>(std::max<std::size_t>(k, 1), x_.size() - 1) - 1;
}

double MonotoneCubic::value(double t) const {
  if (t <= x_.front()) return y_.front();
  if (t >= x_.back()) return y_.back();
  const std::size_t k = interval(t);
  const double h = x_[k + 1] - x_[k];
  const double s = (t - x_[k]) / h;
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  return h00 * y_[k] + h10 * h * slope_[k] + h01 * y_[k + 1] + h11 * h * slope_[k + 1];
}

double MonotoneCubic::derivative(double t) const {
  if (t < x_.front() || t > x_.back()) return 0.0;
  const std::size_t k = interval(t);
  const double h = x_[k + 1] - x_[k];
  const double s = (t - x_[k]) / h;
  const double dh00 = 6 * s * (s - 1) / h, dh10 = (1 - s) * (1 - 3 * s);
  const double dh01 = -dh00, dh11 = s * (3 * s - 2);
  return dh00 * y_[k] + dh10 * slope_[k] + dh01 * y_[k + 1] + dh11 * slope_[k + 1];
}

double MonotoneCubic::integral() const {
  // Integral of a cubic Hermite piece: h (y0 + y1) / 2 + h^2 (d0 - d1) / 12.
  double sum = 0.0;
  for (std::size_t k = 0; k + 1 < x_.size(); ++k) {
    const double h = x_[k + 1] - x_[k];
    sum += h * (y_[k] + y_[k + 1]) / 2.0 + h * h * (slope_[k] - slope_[k + 1]) / 12.0;
  }
  return sum;
}

}  // namespace emusim
