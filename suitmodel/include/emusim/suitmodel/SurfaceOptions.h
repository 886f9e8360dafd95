#pragma once
// Discretization of the Everett surface (thesis section 3.1.3.5).

namespace emusim {

enum class SurfaceInterpolation {
  // The thesis's cells: bilinear A + B a + C b + D a b in square cells (eq. 3.13), linear
  // A + B a + C b in the triangular cells on the diagonal (eq. 3.14). Continuous; its first
  // derivative jumps at cell edges (the kinks of the thesis's Figure 4.1).
  Bilinear,
  // C1 bicubic Hermite cells whose node slopes are the shape-preserving Fritsch-Butland slopes
  // along each grid line (thesis section 5.1's recommended improvement): smooth torque slopes,
  // no overshoot and monotone along every grid line where the node values are. Caveat: with
  // zero twist the mixed derivative can change sign inside a cell even where every node mixed
  // difference is >= 0, so passivity of small minor loops is NOT guaranteed (a synthetic family
  // gave -3e-3 J on a 4-degree loop; the shipped loops dip by ~5e-9 N m). Use Bilinear where
  // passivity must hold exactly.
  SmoothMonotone,
};

struct SurfaceOptions {
  double nodeSpacing_deg = 2.0;  // thesis: 2 degrees; the last cell may be shorter
  SurfaceInterpolation interpolation = SurfaceInterpolation::Bilinear;
};

}  // namespace emusim
