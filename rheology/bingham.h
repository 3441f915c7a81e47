// Breach: Bingham plastic, eta = tau_y / gamma_dot + mu_p (Bingham 1922; the ideal law,
// unbounded at rest). At rest the rate is floored at kShearRateFloor (law_parts.h), so eta
// is finite there (1e12 tau_y); cap it with Clamped<Bingham> or use the regularised laws.
#pragma once

#include "core/exec/hd.h"
#include "rheology/law_parts.h"

namespace breach::rheology {

struct Bingham {
  struct Params {
    real tau_y;  // yield stress, Pa, >= 0
    real mu_p;   // plastic viscosity, Pa s, > 0
  };
  static constexpr const char* name = "bingham";
  static constexpr bool has_yield_stress = true;
  static constexpr bool is_regularised = false;

  BREACH_HD static real apparent_viscosity(real shear_rate, const Params& p) {
    return plain_yield_term(p.tau_y, shear_rate) + p.mu_p;
  }
  BREACH_HD static real stress(real shear_rate, const Params& p) { return apparent_viscosity(shear_rate, p) * shear_rate; }
};

BREACH_HD real apparent_viscosity(real shear_rate, const Bingham::Params& p) { return Bingham::apparent_viscosity(shear_rate, p); }
BREACH_HD real stress(real shear_rate, const Bingham::Params& p) { return Bingham::stress(shear_rate, p); }

}  // namespace breach::rheology
