// Breach: power-law (Ostwald-de Waele) fluid, eta = K gamma_dot^(n-1)
// (e.g. Chhabra & Richardson, Non-Newtonian Flow and Applied Rheology, 2nd ed. 2008, ch. 1).
// n < 1 shear-thinning, n > 1 shear-thickening, n = 1 Newtonian with mu = K.
// At rest the rate is floored at kShearRateFloor (law_parts.h): finite, large for n < 1.
#pragma once

#include "core/exec/hd.h"
#include "rheology/law_parts.h"

namespace breach::rheology {

struct PowerLaw {
  struct Params {
    real K;  // consistency, Pa s^n
    real n;  // flow index, dimensionless, > 0
  };
  static constexpr const char* name = "power-law";
  static constexpr bool has_yield_stress = false;
  static constexpr bool is_regularised = false;

  BREACH_HD static real apparent_viscosity(real shear_rate, const Params& p) { return shear_term(p.K, p.n, shear_rate); }
  BREACH_HD static real stress(real shear_rate, const Params& p) { return apparent_viscosity(shear_rate, p) * shear_rate; }
};

BREACH_HD real apparent_viscosity(real shear_rate, const PowerLaw::Params& p) { return PowerLaw::apparent_viscosity(shear_rate, p); }
BREACH_HD real stress(real shear_rate, const PowerLaw::Params& p) { return PowerLaw::stress(shear_rate, p); }

}  // namespace breach::rheology
