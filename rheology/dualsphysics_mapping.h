// Breach: mapping between DualSPHysics' NN-fork phase parameters (v5.0 "NNewtonian",
// PHYSICS.md 3.3 and 11, pitfall 9) and Breach's rheology parameters, both ways, such that
//
//   eta_breach(gamma_dot) == rho * eta_dsph(|D| = gamma_dot / 2)
//
// for Herschel-Bulkley-Papanastasiou and the bi-viscosity law (tests/rheology/test_mapping.cpp
// checks it over rates 1e-4..1e4 1/s). DualSPHysics works in |D| = sqrt(II_D) = gamma_dot/2 and
// in kinematic / specific units: visco is K/rho (m^2 s^(n-2)), tau_yield and tau_max are tau/rho
// (Pa m^3/kg); its eta is kinematic. See rheology/conventions.md.
//
// HBP (tau_max = 0):   tau_y = rho tau_yield,  m = HBP_m / 2,  K = rho visco 2^(1-n),  n = HBP_n.
//   Derivation: tau_yield/(2|D|) (1 - exp(-HBP_m |D|)) = tau_yield (1 - exp(-(HBP_m/2) gd))/gd and
//   visco |D|^(n-1) = visco 2^(1-n) gd^(n-1). (A textbook HBP in gamma_dot therefore needs
//   HBP_m = 2 m and visco = K 2^(n-1) / rho.)
// Bi-viscosity (tau_max > 0): tau_c = rho tau_max, K = rho visco, n = HBP_n, B = Bi_multi.
//   Breach's BiViscosity is written in |D| like eq. 10 (bi_viscosity.h), so only rho enters.
//   DualSPHysics ignores tau_yield and HBP_m in this branch; the reverse mapping sets
//   tau_yield = tau_max and HBP_m = 0.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rheology/bi_viscosity.h"
#include "rheology/herschel_bulkley_papanastasiou.h"

namespace breach::rheology {

// One DualSPHysics NN phase, in its own units (the XML attribute names).
struct DualSphysicsNnPhase {
  double visco = 0;      // kinematic viscosity / consistency K/rho, m^2 s^(n-2)
  double tau_yield = 0;  // specific yield stress tau_y/rho, Pa m^3/kg
  double tau_max = 0;    // specific switch stress of the bi-viscosity branch; 0 = HBP branch
  double Bi_multi = 0;   // bi-viscosity factor B
  double HBP_m = 0;      // Papanastasiou exponent, multiplies |D|, s
  double HBP_n = 1;      // flow index
  double rho = 1000;     // phase density, kg/m^3
};

// What DualSPHysics computes (kinematic eta, m^2/s) at strain rate |D| (1/s), restated from
// PHYSICS.md 3.3 (GetEta_Effective): |D| floored at 1e-18, the HBP yield part capped at
// HBP_m tau_yield, the bi-viscosity branch when tau_max > 0. Double precision, host only: a
// reference for tests and tools.
inline double dualsphysics_eta(const DualSphysicsNnPhase& ph, double strain_rate_d) {
  const double d = std::max(strain_rate_d, 1e-18);
  const double power = ph.visco * std::pow(d, ph.HBP_n - 1.0);
  if (ph.tau_max > 0) {
    if (d <= ph.tau_max / (2.0 * ph.Bi_multi * ph.visco)) return ph.Bi_multi * ph.visco + ph.visco;
    return ph.tau_max / (2.0 * d) + power;
  }
  const double yield = std::min(ph.tau_yield / (2.0 * d) * (1.0 - std::exp(-ph.HBP_m * d)), ph.HBP_m * ph.tau_yield);
  return yield + power;
}

inline HerschelBulkleyPapanastasiou::Params hbp_from_dualsphysics(const DualSphysicsNnPhase& ph) {
  if (ph.tau_max > 0)
    throw std::invalid_argument("hbp_from_dualsphysics: tau_max > 0 selects DualSPHysics' bi-viscosity branch; "
                                "use bi_viscosity_from_dualsphysics");
  const double n = ph.HBP_n;
  return {real(ph.rho * ph.tau_yield), real(ph.rho * ph.visco * std::pow(2.0, 1.0 - n)), real(n), real(ph.HBP_m / 2.0)};
}

inline DualSphysicsNnPhase dualsphysics_from(const HerschelBulkleyPapanastasiou::Params& p, double rho) {
  DualSphysicsNnPhase ph;
  ph.rho = rho;
  ph.tau_yield = double(p.tau_y) / rho;
  ph.visco = double(p.K) * std::pow(2.0, double(p.n) - 1.0) / rho;
  ph.HBP_n = p.n;
  ph.HBP_m = 2.0 * double(p.m);
  return ph;
}

inline BiViscosity::Params bi_viscosity_from_dualsphysics(const DualSphysicsNnPhase& ph) {
  if (!(ph.tau_max > 0))
    throw std::invalid_argument("bi_viscosity_from_dualsphysics: needs tau_max > 0 (DualSPHysics' bi-viscosity branch)");
  return {real(ph.rho * ph.tau_max), real(ph.rho * ph.visco), real(ph.HBP_n), real(ph.Bi_multi)};
}

inline DualSphysicsNnPhase dualsphysics_from(const BiViscosity::Params& p, double rho) {
  DualSphysicsNnPhase ph;
  ph.rho = rho;
  ph.tau_max = double(p.tau_c) / rho;
  ph.tau_yield = ph.tau_max;
  ph.visco = double(p.K) / rho;
  ph.HBP_n = p.n;
  ph.HBP_m = 0;
  ph.Bi_multi = p.B;
  return ph;
}

}  // namespace breach::rheology
