// Breach: Herschel-Bulkley fluid (Herschel & Bulkley 1926), the ideal law
//   tau = tau_y + K gamma_dot^n above the yield stress, i.e. eta = tau_y / gamma_dot + K gamma_dot^(n-1).
// tau_y = 0 gives the power law; n = 1 gives Bingham (mu_p = K). The paper's Carbopol:
// tau_y = 57.12 Pa, K = 15.35 Pa s^n, n = 0.42 (PHYSICS.md 0). Unbounded at rest: the rate is
// floored at kShearRateFloor (law_parts.h); cap with Clamped<HerschelBulkley> for a solver.
#pragma once

#include "core/exec/hd.h"
#include "rheology/law_parts.h"

namespace breach::rheology {

struct HerschelBulkley {
  struct Params {
    real tau_y;  // yield stress, Pa, >= 0
    real K;      // consistency, Pa s^n, > 0
    real n;      // flow index, dimensionless, > 0
  };
  static constexpr const char* name = "herschel-bulkley";
  static constexpr bool has_yield_stress = true;
  static constexpr bool is_regularised = false;

  BREACH_HD static real apparent_viscosity(real shear_rate, const Params& p) {
    return plain_yield_term(p.tau_y, shear_rate) + shear_term(p.K, p.n, shear_rate);
  }
  BREACH_HD static real stress(real shear_rate, const Params& p) { return apparent_viscosity(shear_rate, p) * shear_rate; }
};

BREACH_HD real apparent_viscosity(real shear_rate, const HerschelBulkley::Params& p) {
  return HerschelBulkley::apparent_viscosity(shear_rate, p);
}
BREACH_HD real stress(real shear_rate, const HerschelBulkley::Params& p) { return HerschelBulkley::stress(shear_rate, p); }

}  // namespace breach::rheology
