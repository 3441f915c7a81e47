// Breach: the bi-viscosity law of Chadanowicz et al. (2025, Int. J. Hydraulic Eng. 13(1),
// eq. 10), which is DualSPHysics' NN-fork tau_max / Bi_multi branch (PHYSICS.md 3.3),
// implemented exactly as written there, in DualSPHysics' strain-rate measure
// |D| = sqrt(II_D) = gamma_dot / 2 (gamma_dot = sqrt(2 D:D), Breach's shear rate):
//
//   |D| <= tau_c / (2 K B):  eta = K (B + 1)                       (low-rate "plug" branch)
//   otherwise:               eta = tau_c / (2 |D|) + K |D|^(n-1)
//
// Parameters: tau_c (Pa, the stress at the switch, DualSPHysics' tau_max), K (Pa s^n,
// see below), n, B (the Bi_multi factor, dimensionless). Dynamic viscosity, Pa s.
//
// How the power-law part maps with the rate (decided here): K multiplies |D|^(n-1), as in
// eq. 10, NOT gamma_dot^(n-1). With |D| = gamma_dot/2 the upper branch is
//   eta = tau_c / gamma_dot + K 2^(1-n) gamma_dot^(n-1):
// the yield part is exactly Bingham/HB's tau_y / gamma_dot, the power part is that of a
// Herschel-Bulkley fluid of consistency K_HB = K 2^(1-n). So:
// * to match a Herschel-Bulkley fit (tau_y, K_HB, n) above the switch, use
//   bi_viscosity_from_herschel_bulkley(): K = K_HB 2^(n-1) (tau_c = tau_y);
// * the paper entered the HB K directly (visco = K/rho in DualSPHysics), which is
//   bi_viscosity_paper_literal(): its upper branch has 2^(1-n) = 1.49 times the fitted power
//   part for n = 0.42. For n = 1 the two coincide.
//
// Consequences (PHYSICS.md 0): with the paper's Carbopol (tau_c = 57.12 Pa, K = 15.35, n =
// 0.42, literal) and B = 0.005, the low branch covers |D| <= 57.12/(2 * 15.35 * 0.005) = 372
// 1/s (gamma_dot <= 744 1/s), where eta = 1.005 K = 15.43 Pa s: at dam-break rates (1-50
// 1/s) the gel is a Newtonian 15.4 Pa s fluid and never arrests. The law is continuous at
// the switch only for n = 1 (both sides K (B + 1)); for n < 1 eta drops there by the factor
// (B + |D_s|^(n-1)) / (B + 1) (to 0.037 times for the case above), and the stress is not
// monotonic in the rate. Rate 0 is in the low branch (finite, no floor needed; the floor of
// law_parts.h still applies to the upper branch when tau_c = 0).
#pragma once

#include <cmath>

#include "core/exec/hd.h"
#include "rheology/herschel_bulkley.h"
#include "rheology/law_parts.h"

namespace breach::rheology {

struct BiViscosity {
  struct Params {
    real tau_c;  // stress at the branch switch (DualSPHysics tau_max * rho), Pa, >= 0
    real K;      // consistency multiplying |D|^(n-1), Pa s^n, > 0 (see the header comment)
    real n;      // flow index, dimensionless, > 0
    real B;      // bi-viscosity factor (DualSPHysics Bi_multi), dimensionless, > 0
  };
  static constexpr const char* name = "bi-viscosity";
  static constexpr bool has_yield_stress = true;
  static constexpr bool is_regularised = true;

  // |D| at the branch switch, 1/s (gamma_dot there is twice this).
  BREACH_HD static real switch_strain_rate(const Params& p) { return p.tau_c / (real(2) * p.K * p.B); }

  BREACH_HD static real apparent_viscosity(real shear_rate, const Params& p) {
    const real d = real(0.5) * shear_rate;  // |D|
    if (d <= switch_strain_rate(p)) return p.K * (p.B + real(1));
    const real df = real(0.5) * floored_rate(shear_rate);
    return p.tau_c / (real(2) * df) + p.K * powf(df, p.n - real(1));
  }
  BREACH_HD static real stress(real shear_rate, const Params& p) { return apparent_viscosity(shear_rate, p) * shear_rate; }
};

BREACH_HD real apparent_viscosity(real shear_rate, const BiViscosity::Params& p) { return BiViscosity::apparent_viscosity(shear_rate, p); }
BREACH_HD real stress(real shear_rate, const BiViscosity::Params& p) { return BiViscosity::stress(shear_rate, p); }

// Host-side conversions (std::pow; not for device code).
// Upper branch equal to Herschel-Bulkley (tau_y, K, n) for every rate above the switch.
inline BiViscosity::Params bi_viscosity_from_herschel_bulkley(const HerschelBulkley::Params& hb, real B) {
  return {hb.tau_y, real(double(hb.K) * std::pow(2.0, double(hb.n) - 1.0)), hb.n, B};
}
// As the paper did: the HB consistency entered unchanged as the |D| consistency.
inline BiViscosity::Params bi_viscosity_paper_literal(const HerschelBulkley::Params& hb, real B) {
  return {hb.tau_y, hb.K, hb.n, B};
}
// The Herschel-Bulkley law equal to the upper branch (inverse of the first conversion).
inline HerschelBulkley::Params herschel_bulkley_of_upper_branch(const BiViscosity::Params& bv) {
  return {bv.tau_c, real(double(bv.K) * std::pow(2.0, 1.0 - double(bv.n))), bv.n};
}

}  // namespace breach::rheology
