// Breach: the named parts every viscosity law is built from (STYLE.md 4): the shear-rate
// floor, the shear (power-law) term, the plain and the Papanastasiou yield terms.
//
// Conventions (rheology/conventions.md): the shear rate is gamma_dot = sqrt(2 D:D) in 1/s,
// viscosities are DYNAMIC (Pa s), stresses in Pa. Kinematic conversion (divide by rho) is
// the caller's business, never done here.
#pragma once

#include <cmath>

#include "core/exec/hd.h"

namespace breach::rheology {

// Shear-rate floor, 1/s. Every law evaluates its viscosity at max(rate, kShearRateFloor), so
// a particle at rest (rate 0, or a tiny negative rate from round-off) gets a finite value.
// In single precision the worst terms at the floor stay far from overflow (float max 3.4e38):
//   shear term K r^(n-1) <= K * 1e12 for any n > 0 (1e12^(1-n), n -> 0), e.g. 8.6e6 K at
//   n = 0.42; plain yield term tau_y / r = 1e12 tau_y (5.7e13 Pa s for the paper's Carbopol).
// Finite is not small: such viscosities make the viscous time step collapse (PHYSICS.md 11,
// pitfall 7). Cap them with Clamped<Law> (clamped.h) or use a regularised law.
// A NaN rate propagates (it is not hidden by the floor).
inline constexpr real kShearRateFloor = real(1e-12);

BREACH_HD real floored_rate(real rate) { return rate < kShearRateFloor ? kShearRateFloor : rate; }

// Shear term K r^(n-1) (Pa s), r the floored rate. n = 1 gives K exactly (powf(x, 0) = 1).
BREACH_HD real shear_term(real K, real n, real rate) { return K * powf(floored_rate(rate), n - real(1)); }

// Plain (ideal) yield term tau_y / r (Pa s): unbounded as r -> 0, finite at the floor.
BREACH_HD real plain_yield_term(real tau_y, real rate) { return tau_y / floored_rate(rate); }

// (1 - exp(-x)) / x for x >= 0. Below kPapanastasiouSeriesSwitch a series avoids the
// cancellation of 1 - exp(-x) (STYLE.md 4; GPUSPH does the same): truncation error
// x^4/120 < 1e-14 there. Above it, -expm1(-x)/x, accurate to a few ulp (so the two sides
// of the switch agree to float rounding).
inline constexpr real kPapanastasiouSeriesSwitch = real(1e-3);

BREACH_HD real one_minus_exp_over_x(real x) {
  if (x < kPapanastasiouSeriesSwitch)
    return real(1) - x * (real(1) / real(2) - x * (real(1) / real(6) - x * (real(1) / real(24))));
  return -expm1f(-x) / x;
}

// Papanastasiou (1987) yield term tau_y (1 - exp(-m r)) / r = tau_y m (1 - exp(-x))/x with
// x = m r (Pa s): bounded by tau_y m, its value at r = 0.
BREACH_HD real papanastasiou_yield_term(real tau_y, real m, real rate) {
  const real r = floored_rate(rate);
  return tau_y * m * one_minus_exp_over_x(m * r);
}

}  // namespace breach::rheology
