// Breach: Wendland C2 ("quintic") kernel, Wendland (1995); support 2h, q = r/h in [0, 2].
//   W = alpha (1 - q/2)^4 (2q + 1),  alpha = 21/(16 pi h^3) (3D), 7/(4 pi h^2) (2D).
//   grad_i W_ij = F(r) r_ij with F = -5 alpha/h^2 (1 - q/2)^3  (PHYSICS.md section 1).
#pragma once

#include "core/exec/hd.h"

namespace breach {

struct WendlandC2 {
  static constexpr const char* name = "wendland";
  real h, inv_h, alpha, grad_coef;  // grad_coef = -5 alpha / h^2

  static WendlandC2 make(double h, int dim) {
    const double pi = 3.14159265358979323846;
    const double a = dim == 3 ? 21.0 / (16.0 * pi * h * h * h) : 7.0 / (4.0 * pi * h * h);
    return WendlandC2{real(h), real(1.0 / h), real(a), real(-5.0 * a / (h * h))};
  }
  BREACH_HD real w(real r) const {
    const real q = r * inv_h;
    if (q >= real(2)) return 0;
    const real t = real(1) - real(0.5) * q;
    const real t2 = t * t;
    return alpha * t2 * t2 * (real(2) * q + real(1));
  }
  // F such that grad_i W_ij = F * r_ij.
  BREACH_HD real f(real r) const {
    const real q = r * inv_h;
    if (q >= real(2)) return 0;
    const real t = real(1) - real(0.5) * q;
    return grad_coef * t * t * t;
  }
  // Monaghan's tensile correction is used with the cubic spline only.
  BREACH_HD real tensile_factor(real) const { return 0; }
  static constexpr bool has_tensile_correction = false;
};

}  // namespace breach
