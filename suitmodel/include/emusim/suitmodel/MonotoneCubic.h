#pragma once
// Shape-preserving C1 piecewise-cubic interpolation of 1-D data (Fritsch & Carlson 1980,
// with the Fritsch-Butland weighted harmonic-mean slopes used by MATLAB's pchip): no
// overshoot, monotone wherever the data are monotone. Used for the major-loop branches
// between their tabulated angles and for the smooth Everett-surface option.
#include <cstddef>
#include <vector>

namespace emusim {

class MonotoneCubic {
public:
  MonotoneCubic() = default;
  // x strictly increasing, same size as y, at least 2 points (asserted by the callers' checks).
  MonotoneCubic(std::vector<double> x, std::vector<double> y);

  // Node slopes the interpolant uses (exposed for the 2-D surface construction).
  static std::vector<double> shapePreservingSlopes(const std::vector<double>& x,
                                                   const std::vector<double>& y);

  // Value at t; t outside [x.front(), x.back()] is clamped (saturation, no extrapolation).
  double value(double t) const;
  double derivative(double t) const;  // 0 outside the data range
  // Exact integral of the interpolant over its whole data range.
  double integral() const;
  double xMin() const { return x_.front(); }
  double xMax() const { return x_.back(); }

private:
  std::size_t interval(double t) const;
  std::vector<double> x_, y_, slope_;
};

}  // namespace emusim
