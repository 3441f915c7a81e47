// Breach: Newtonian fluid, eta = mu (dynamic viscosity, Pa s), independent of shear rate.
#pragma once

#include "core/exec/hd.h"
#include "rheology/law_parts.h"

namespace breach::rheology {

struct Newtonian {
  struct Params {
    real mu;  // dynamic viscosity, Pa s
  };
  static constexpr const char* name = "newtonian";
  static constexpr bool has_yield_stress = false;
  static constexpr bool is_regularised = false;

  BREACH_HD static real apparent_viscosity(real /*shear_rate*/, const Params& p) { return p.mu; }
  BREACH_HD static real stress(real shear_rate, const Params& p) { return apparent_viscosity(shear_rate, p) * shear_rate; }
};

BREACH_HD real apparent_viscosity(real shear_rate, const Newtonian::Params& p) { return Newtonian::apparent_viscosity(shear_rate, p); }
BREACH_HD real stress(real shear_rate, const Newtonian::Params& p) { return Newtonian::stress(shear_rate, p); }

}  // namespace breach::rheology
