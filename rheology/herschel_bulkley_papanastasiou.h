// Breach: Herschel-Bulkley-Papanastasiou (Papanastasiou 1987, J. Rheol. 31:385; the HB
// extension as in Mitsoulis 2007, Rheology Reviews), the exponentially regularised law
//   eta = tau_y (1 - exp(-m gamma_dot)) / gamma_dot + K gamma_dot^(n-1),
// with m (s) the regularisation time, written in Breach's gamma_dot = sqrt(2 D:D).
// The yield part is bounded: its value at rate 0 is tau_y m (series for m gamma_dot < 1e-3,
// law_parts.h), so eta(0) = tau_y m + K kShearRateFloor^(n-1) (the shear term is floored like
// the power law's). For gamma_dot >> 1/m it tends to Herschel-Bulkley: the relative
// difference is below exp(-m gamma_dot).
// DualSPHysics' NN fork writes the same law in |D| = gamma_dot/2, so its HBP_m is 2 m and its
// consistency differs by 2^(n-1): see rheology/dualsphysics_mapping.h.
#pragma once

#include "core/exec/hd.h"
#include "rheology/law_parts.h"

namespace breach::rheology {

struct HerschelBulkleyPapanastasiou {
  struct Params {
    real tau_y;  // yield stress, Pa, >= 0
    real K;      // consistency, Pa s^n, > 0
    real n;      // flow index, dimensionless, > 0
    real m;      // regularisation time, s, > 0
  };
  static constexpr const char* name = "herschel-bulkley-papanastasiou";
  static constexpr bool has_yield_stress = true;
  static constexpr bool is_regularised = true;

  BREACH_HD static real apparent_viscosity(real shear_rate, const Params& p) {
    return papanastasiou_yield_term(p.tau_y, p.m, shear_rate) + shear_term(p.K, p.n, shear_rate);
  }
  BREACH_HD static real stress(real shear_rate, const Params& p) { return apparent_viscosity(shear_rate, p) * shear_rate; }
};

BREACH_HD real apparent_viscosity(real shear_rate, const HerschelBulkleyPapanastasiou::Params& p) {
  return HerschelBulkleyPapanastasiou::apparent_viscosity(shear_rate, p);
}
BREACH_HD real stress(real shear_rate, const HerschelBulkleyPapanastasiou::Params& p) {
  return HerschelBulkleyPapanastasiou::stress(shear_rate, p);
}

}  // namespace breach::rheology
