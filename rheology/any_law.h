// Breach: one viscosity law chosen at run time, for the solver's passes.
//
// The laws themselves are compile-time types (one header each, registry.h dispatches them
// for tools). The solver instead evaluates the scene's law through AnyLaw: a small
// BREACH_HD value holding the law's id, its parameters and the optional eta_max cap, with a
// switch on the id. The id is the same for every particle, so on the GPU every thread takes
// the same branch (no divergence) and the force pass is compiled once for all laws instead
// of once per law (which would multiply the 2 kernels x 4 diffusion modes by 12).
// The arithmetic is the laws' own functions: AnyLaw adds no formula.
#pragma once

#include "core/exec/hd.h"
#include "rheology/bi_viscosity.h"
#include "rheology/bingham.h"
#include "rheology/herschel_bulkley.h"
#include "rheology/herschel_bulkley_papanastasiou.h"
#include "rheology/law_id.h"
#include "rheology/newtonian.h"
#include "rheology/power_law.h"

namespace breach::rheology {

struct AnyLaw {
  LawId id = LawId::newtonian;
  bool clamped = false;
  real eta_max = 0;  // Pa s, used when clamped
  Newtonian::Params newtonian{};
  PowerLaw::Params power_law{};
  Bingham::Params bingham{};
  HerschelBulkley::Params herschel_bulkley{};
  HerschelBulkleyPapanastasiou::Params hbp{};
  BiViscosity::Params bi_viscosity{};

  // Apparent dynamic viscosity, Pa s, at shear rate sqrt(2 D:D), 1/s.
  BREACH_HD real apparent_viscosity(real rate) const {
    real eta;
    switch (id) {
      case LawId::newtonian: eta = Newtonian::apparent_viscosity(rate, newtonian); break;
      case LawId::power_law: eta = PowerLaw::apparent_viscosity(rate, power_law); break;
      case LawId::bingham: eta = Bingham::apparent_viscosity(rate, bingham); break;
      case LawId::herschel_bulkley: eta = HerschelBulkley::apparent_viscosity(rate, herschel_bulkley); break;
      case LawId::herschel_bulkley_papanastasiou:
        eta = HerschelBulkleyPapanastasiou::apparent_viscosity(rate, hbp);
        break;
      default: eta = BiViscosity::apparent_viscosity(rate, bi_viscosity); break;
    }
    return (clamped && eta > eta_max) ? eta_max : eta;  // a NaN from the law propagates
  }
  BREACH_HD real stress(real rate) const { return apparent_viscosity(rate) * rate; }
};

}  // namespace breach::rheology
