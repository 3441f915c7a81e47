// Breach: a maximum-viscosity cap for any law, eta = min(eta_law(rate), eta_max)
// (the shear-rate/viscosity clamp of STYLE.md 4; SPHinXsys clamps the same way).
// Clamped<Law>::Params holds the law's parameters and eta_max (Pa s, > 0). The cap bounds
// the viscous time step dt = h^2 / (lambda eta_max / rho) (PHYSICS.md 3.3, pitfall 7) and
// keeps the stress monotonic when the law's is: below the cap the stress is eta_max * rate.
#pragma once

#include "core/exec/hd.h"

namespace breach::rheology {

template <class Law>
struct ClampedParams {
  typename Law::Params law;
  real eta_max;  // maximum dynamic viscosity, Pa s, > 0
};

template <class Law>
struct Clamped {
  using law_type = Law;
  using Params = ClampedParams<Law>;
  // The name of the capped law; is_clamped tells the variant apart.
  static constexpr const char* name = Law::name;
  static constexpr bool is_clamped = true;
  static constexpr bool has_yield_stress = Law::has_yield_stress;
  static constexpr bool is_regularised = true;  // bounded at rest by construction

  BREACH_HD static real apparent_viscosity(real shear_rate, const Params& p) {
    const real eta = Law::apparent_viscosity(shear_rate, p.law);
    return eta > p.eta_max ? p.eta_max : eta;  // a NaN from the law propagates
  }
  BREACH_HD static real stress(real shear_rate, const Params& p) { return apparent_viscosity(shear_rate, p) * shear_rate; }
};

template <class Law>
BREACH_HD real apparent_viscosity(real shear_rate, const ClampedParams<Law>& p) {
  return Clamped<Law>::apparent_viscosity(shear_rate, p);
}
template <class Law>
BREACH_HD real stress(real shear_rate, const ClampedParams<Law>& p) {
  return Clamped<Law>::stress(shear_rate, p);
}

}  // namespace breach::rheology
