#include "emusim/suitmodel/EverettSurface.h"

#include "emusim/foundation/Error.h"
#include "AngleGrid.h"
#include "emusim/suitmodel/MonotoneCubic.h"
#include "emusim/foundation/Units.h"

#include <array>
#include <cmath>
#include <sstream>

namespace emusim {
namespace {

// Torque on a reversal curve at angle b, linear between its samples (keeps the curves'
// ordering, hence the validity rule, exactly as the data have it).
double curveTorque_Nm(const ReversalCurve& c, double b) {
  const auto& x = c.angle_rad;
  if (b <= x.front()) return c.torque_Nm.front();
  if (b >= x.back()) return c.torque_Nm.back();
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), b) - x.begin()) - 1;
  const double t = (b - x[k]) / (x[k + 1] - x[k]);
  return c.torque_Nm[k] + t * (c.torque_Nm[k + 1] - c.torque_Nm[k]);
}


// Cubic on [0, h] from end values v0, v1 and end slopes d0, d1: monomial coefficients c0..c3.
std::array<std::array<double, 4>, 4> hermiteToMonomial(double h) {
  // rows: c0..c3; columns: v0, v1, d0, d1
  return {{{1, 0, 0, 0},
           {0, 0, 1, 0},
           {-3 / (h * h), 3 / (h * h), -2 / h, -1 / h},
           {2 / (h * h * h), -2 / (h * h * h), 1 / (h * h), 1 / (h * h)}}};
}

// E at the nodes (row = alpha node, column = beta node, antisymmetric): at fixed beta,
// piecewise linear in the reversal angle through the diagonal (E = 0) and every reversal curve
// that reaches beta.
std::vector<double> nodeValues_Nm(const TransitionFamily& family, const std::vector<double>& node_rad) {
  const std::size_t n = node_rad.size();
  std::vector<double> value(n * n, 0.0);
  double shortestCell = family.maxAngle_rad() - family.minAngle_rad();
  for (std::size_t i = 0; i + 1 < n; ++i) shortestCell = std::min(shortestCell, node_rad[i + 1] - node_rad[i]);
  const double reachTolerance = std::min(1e-12, 1e-9 * shortestCell);
  for (std::size_t j = 0; j < n; ++j) {
    const double beta = node_rad[j];
    std::vector<double> anchorAlpha{beta}, anchorE{0.0};
    for (const ReversalCurve& c : family.curves()) {
      // A curve reversing at (or within round-off above) beta does not reach it. The tolerance
      // is far below the shortest cell, so the curve reversing at the maximum angle always
      // anchors every beta below it.
      if (c.reversal_rad <= beta + reachTolerance) continue;
      anchorAlpha.push_back(c.reversal_rad);
      anchorE.push_back(0.5 * (c.torque_Nm.back() - curveTorque_Nm(c, beta)));
    }
    if (j + 1 < n && anchorAlpha.size() < 2)
      throw Error(family.name() + ": no reversal curve reaches " + detail::degreesText(beta) +
                  " deg, below the maximum angle " + detail::degreesText(family.maxAngle_rad()) + " deg");
    for (std::size_t i = j + 1; i < n; ++i) {
      const double alpha = node_rad[i];
      std::size_t k = 1;
      while (k + 1 < anchorAlpha.size() && anchorAlpha[k] < alpha) ++k;
      const double t = (alpha - anchorAlpha[k - 1]) / (anchorAlpha[k] - anchorAlpha[k - 1]);
      const double e = anchorE[k - 1] + std::min(t, 1.0) * (anchorE[k] - anchorE[k - 1]);
      value[i * n + j] = e;
      value[j * n + i] = -e;
    }
  }
  return value;
}

// Round-off allowance of the validity checks: 1e-12 of the largest node value (at least 1 N m).
double roundOffTolerance_Nm(const std::vector<double>& value_Nm) {
  double scale = 1.0;
  for (double v : value_Nm) scale = std::max(scale, std::abs(v));
  return 1e-12 * scale;
}

// Validity rule (see header): E >= 0 below the diagonal and no negative mixed difference in any
// cell. Returns the smallest mixed difference (at most 0).
double checkValidityRule(const EverettSurface& s, double tol) {
  const std::size_t n = s.nodeCount();
  const std::vector<double>& node_rad = s.nodes_rad();
  double minMixedDifference = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const double e = s.nodeValue_Nm(i, j);
      if (e < -tol)
        throw Error(s.name() + ": invalid reversal-curve family: the curve from " + detail::degreesText(node_rad[i]) +
                    " deg rises above the increasing branch at " + detail::degreesText(node_rad[j]) +
                    " deg (E = " + std::to_string(e) + " N m < 0)");
      if (i + 1 < n) {  // square cell alpha i..i+1, beta j..j+1 (j + 1 <= i: inside the triangle)
        const double mixed = s.nodeValue_Nm(i + 1, j + 1) - s.nodeValue_Nm(i + 1, j) -
                             s.nodeValue_Nm(i, j + 1) + s.nodeValue_Nm(i, j);
        minMixedDifference = std::min(minMixedDifference, mixed);
        if (mixed < -tol)
          throw Error(s.name() + ": invalid reversal-curve family: negative Preisach density "
                      "(validity rule of thesis eq. 3.11) in the cell alpha " +
                      detail::degreesText(node_rad[i]) + ".." + detail::degreesText(node_rad[i + 1]) + " deg, beta " +
                      detail::degreesText(node_rad[j]) + ".." + detail::degreesText(node_rad[j + 1]) +
                      " deg: mixed difference " + std::to_string(mixed) + " N m; curves reversing "
                      "at higher angles must be flatter there");
      }
    }
  }
  return minMixedDifference;
}

// Monotone major branches: with the mixed differences >= 0 they make every leg monotone
// (rising legs never lose torque, falling legs never gain it).
void checkMonotoneBranches(const EverettSurface& s, double tol) {
  const std::size_t n = s.nodeCount();
  const std::vector<double>& node_rad = s.nodes_rad();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (s.nodeValue_Nm(i + 1, 0) < s.nodeValue_Nm(i, 0) - tol)
      throw Error(s.name() + ": the increasing branch falls between " + detail::degreesText(node_rad[i]) + " and " +
                  detail::degreesText(node_rad[i + 1]) + " deg: rising legs would lose torque");
    if (s.nodeValue_Nm(n - 1, i) < s.nodeValue_Nm(n - 1, i + 1) - tol)
      throw Error(s.name() + ": the decreasing branch falls between " + detail::degreesText(node_rad[i]) + " and " +
                  detail::degreesText(node_rad[i + 1]) + " deg: falling legs would gain torque");
  }
}

}  // namespace

EverettSurface EverettSurface::fromFamily(const TransitionFamily& family, const SurfaceOptions& options) {
  if (!(options.nodeSpacing_deg > 0.0) || !std::isfinite(options.nodeSpacing_deg))
    throw Error("surface options: nodeSpacing_deg must be > 0");
  EverettSurface s;
  s.name_ = family.name();
  s.minAngle_rad_ = family.minAngle_rad();
  s.maxAngle_rad_ = family.maxAngle_rad();
  s.negativeSaturation_Nm_ = family.negativeSaturation_Nm();
  s.smooth_ = options.interpolation == SurfaceInterpolation::SmoothMonotone;
  const double spacing = options.nodeSpacing_deg * kRadPerDeg;
  s.node_rad_ = detail::uniformGridNodes(s.minAngle_rad_, s.maxAngle_rad_, spacing, "surface options: nodeSpacing_deg");
  s.inverseSpacing_ = 1.0 / spacing;
  s.cellsPerSide_ = s.node_rad_.size() - 1;
  s.value_Nm_ = nodeValues_Nm(family, s.node_rad_);
  const double tol = roundOffTolerance_Nm(s.value_Nm_);
  s.minMixedDifference_Nm_ = checkValidityRule(s, tol);
  checkMonotoneBranches(s, tol);
  if (s.smooth_) s.buildSmoothCells();
  else s.buildBilinearCells();
  return s;
}

void EverettSurface::buildBilinearCells() {
  // On the diagonal cells the antisymmetric corner values make D = 0, so the cell is the
  // thesis's triangular plane (eq. 3.14) on each side of the diagonal.
  const std::size_t n = nodeCount(), m = cellsPerSide_;
  coefficients_.assign(m * m * 4, 0.0);
  for (std::size_t i = 0; i < m; ++i) {
    const double hx = node_rad_[i + 1] - node_rad_[i];
    for (std::size_t j = 0; j < m; ++j) {
      const double hy = node_rad_[j + 1] - node_rad_[j];
      const double f00 = value_Nm_[i * n + j], f10 = value_Nm_[(i + 1) * n + j];
      const double f01 = value_Nm_[i * n + j + 1], f11 = value_Nm_[(i + 1) * n + j + 1];
      double* c = &coefficients_[(i * m + j) * 4];
      c[0] = f00;
      c[1] = (f10 - f00) / hx;
      c[2] = (f01 - f00) / hy;
      c[3] = (f11 - f10 - f01 + f00) / (hx * hy);
    }
  }
}

void EverettSurface::buildSmoothCells() {
  const std::size_t n = nodeCount(), m = cellsPerSide_;
  // Shape-preserving node slopes along each grid line of the extended square grid.
  std::vector<double> dAlpha(n * n), dBeta(n * n), line(n);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) line[i] = value_Nm_[i * n + j];
    const std::vector<double> d = MonotoneCubic::shapePreservingSlopes(node_rad_, line);
    for (std::size_t i = 0; i < n; ++i) dAlpha[i * n + j] = d[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) line[j] = value_Nm_[i * n + j];
    const std::vector<double> d = MonotoneCubic::shapePreservingSlopes(node_rad_, line);
    for (std::size_t j = 0; j < n; ++j) dBeta[i * n + j] = d[j];
  }
  coefficients_.assign(m * m * 16, 0.0);
  for (std::size_t i = 0; i < m; ++i) {
    const auto Mx = hermiteToMonomial(node_rad_[i + 1] - node_rad_[i]);
    for (std::size_t j = 0; j < m; ++j) {
      const auto My = hermiteToMonomial(node_rad_[j + 1] - node_rad_[j]);
      auto at = [&](const std::vector<double>& v, std::size_t di, std::size_t dj) {
        return v[(i + di) * n + (j + dj)];
      };
      // G[r][q]: r over (value at x0, value at x1, slope at x0, slope at x1) in alpha,
      // q likewise in beta; the twist (mixed slope) is zero at the nodes.
      const double G[4][4] = {
          {at(value_Nm_, 0, 0), at(value_Nm_, 0, 1), at(dBeta, 0, 0), at(dBeta, 0, 1)},
          {at(value_Nm_, 1, 0), at(value_Nm_, 1, 1), at(dBeta, 1, 0), at(dBeta, 1, 1)},
          {at(dAlpha, 0, 0), at(dAlpha, 0, 1), 0.0, 0.0},
          {at(dAlpha, 1, 0), at(dAlpha, 1, 1), 0.0, 0.0}};
      double* c = &coefficients_[(i * m + j) * 16];
      for (int p = 0; p < 4; ++p)
        for (int q = 0; q < 4; ++q) {
          double sum = 0.0;
          for (int r = 0; r < 4; ++r)
            for (int t = 0; t < 4; ++t) sum += Mx[p][r] * G[r][t] * My[q][t];
          c[p * 4 + q] = sum;
        }
    }
  }
}

}  // namespace emusim
