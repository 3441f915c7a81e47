// Breach: the hydrostatic density difference of Fourtakas et al. (2019) density diffusion
// (PHYSICS.md section 4), per pair of the force pass:
//
//   rho_h(dz) = rho0 [(1 + a dz)^(1/gamma) - 1],   a = rho0 |g| / B,   dz = z_i - z_j,
//
// the density difference that Tait's equation of state gives over a height dz of still water.
//
// How it is evaluated. In a kernel support a dz is small: a = gamma |g| / c0^2, so for the
// 3D Carbopol gate (c0 = 24 m/s, 2h = 16 mm) |a dz| <= 1.3e-3, and for any scene whose c0 is
// at least 10 sqrt(|g| H) it stays below gamma (2h / H) / 100. There the binomial series
//
//   (1 + x)^k - 1 = k x (1 + c1 x + c2 x^2 + c3 x^3 + R),  k = 1/gamma,
//   c1 = (k - 1)/2,  c2 = c1 (k - 2)/3,  c3 = c2 (k - 3)/4,  |R| ~ |c4| x^4,
//
// is both cheaper and more accurate than pow: four multiply-adds instead of a full-precision
// powf (tens of instructions per pair on the GPU), and no cancellation, where powf(1 + x, k) - 1
// in single precision loses the bits of x that 1 + x rounds away (a relative error of about
// 6e-8 / |x|: 6e-5 at x = 1e-3). The series is used where its truncation |c4| x^4 stays below
// 1e-8 relative (x_max, set from gamma); beyond it, powf as before.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/exec/hd.h"

namespace breach {

struct HydrostaticDensity {
  real a = 0;      // rho0 |g| / B, 1/m
  real lin = 0;    // rho0 k a: the first-order coefficient, kg/m^4 (rho_h ~ lin dz)
  real c1 = 0, c2 = 0, c3 = 0;
  real x_max = 0;  // |a dz| <= x_max: the series; beyond: powf
  real rho0 = 0, k = 1;

  static HydrostaticDensity make(double rho0, double a, double gamma) {
    HydrostaticDensity h;
    const double k = 1.0 / gamma;
    const double c1 = (k - 1) / 2, c2 = c1 * (k - 2) / 3, c3 = c2 * (k - 3) / 4, c4 = c3 * (k - 4) / 5;
    h.a = real(a);
    h.lin = real(rho0 * k * a);
    h.c1 = real(c1);
    h.c2 = real(c2);
    h.c3 = real(c3);
    // |c4| x^4 <= 1e-8; capped at 0.05, where the series' later terms stay well behaved.
    h.x_max = real(std::min(0.05, std::pow(1e-8 / std::max(std::abs(c4), 1e-30), 0.25)));
    h.rho0 = real(rho0);
    h.k = real(k);
    return h;
  }

  BREACH_HD real operator()(real dz) const {
    const real x = a * dz;
    if (fabsf(x) <= x_max) return lin * dz * (real(1) + x * (c1 + x * (c2 + x * c3)));
    return rho0 * (powf(real(1) + x, k) - real(1));
  }
};

}  // namespace breach
