// Breach: Tait (Cole) equation of state, p = B [(rho/rho0)^gamma - 1], B = c0^2 rho0 / gamma
// (Monaghan 1994; PHYSICS.md section 2).
#pragma once

#include <cmath>

#include "core/exec/hd.h"

namespace breach {

struct TaitEos {
  real rho0, b, gamma, inv_rho0, c0;

  static TaitEos make(double rho0, double c0, double gamma) {
    return TaitEos{real(rho0), real(c0 * c0 * rho0 / gamma), real(gamma), real(1.0 / rho0), real(c0)};
  }
  BREACH_HD real pressure(real rho) const {
    const real x = rho * inv_rho0;
    if (gamma == real(7)) {  // the common case, without a pow()
      const real x2 = x * x, x4 = x2 * x2;
      return b * (x4 * x2 * x - real(1));
    }
    return b * (powf(x, gamma) - real(1));
  }
  // Inverse: the density at which the EOS gives pressure p (p > -B).
  BREACH_HD real density(real p) const { return rho0 * powf(real(1) + p / b, real(1) / gamma); }
};

}  // namespace breach
