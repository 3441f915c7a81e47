// Breach: cubic B-spline kernel, Monaghan & Lattanzio (1985); support 2h, q = r/h.
//   W = alpha (1 - 1.5 q^2 + 0.75 q^3)   for q <= 1
//   W = alpha 0.25 (2 - q)^3              for 1 < q <= 2
//   alpha = 1/(pi h^3) (3D), 10/(7 pi h^2) (2D).
// With this kernel the pressure term carries Monaghan's (2000) tensile correction
// f^4 (R_i + R_j), f = W(r)/W(dp). DualSPHysics evaluates W(dp) at q = 1/1.5, which assumes
// h = 1.5 dp; Breach evaluates it at the scene's true q = dp/h (PHYSICS.md 11, quirk list).
#pragma once

#include "core/exec/hd.h"

namespace breach {

struct CubicSpline {
  static constexpr const char* name = "cubic";
  real h, inv_h, alpha, inv_w_dp;

  static CubicSpline make(double h, int dim, double dp) {
    const double pi = 3.14159265358979323846;
    const double a = dim == 3 ? 1.0 / (pi * h * h * h) : 10.0 / (7.0 * pi * h * h);
    CubicSpline k{real(h), real(1.0 / h), real(a), 0};
    k.inv_w_dp = real(1.0 / k.w(real(dp)));
    return k;
  }
  BREACH_HD real w(real r) const {
    const real q = r * inv_h;
    if (q >= real(2)) return 0;
    if (q <= real(1)) return alpha * (real(1) - real(1.5) * q * q + real(0.75) * q * q * q);
    const real t = real(2) - q;
    return alpha * real(0.25) * t * t * t;
  }
  BREACH_HD real f(real r) const {
    const real q = r * inv_h;
    if (q >= real(2) || r <= real(0)) return 0;
    const real c = alpha * inv_h / r;
    if (q <= real(1)) return c * (real(-3) * q + real(2.25) * q * q);
    const real t = real(2) - q;
    return c * real(-0.75) * t * t;
  }
  // f^4 with f = W(r) / W(dp).
  BREACH_HD real tensile_factor(real r) const {
    const real f = w(r) * inv_w_dp;
    const real f2 = f * f;
    return f2 * f2;
  }
  static constexpr bool has_tensile_correction = true;
};

}  // namespace breach
