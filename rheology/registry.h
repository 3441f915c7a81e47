// Breach: the rheology registry (STYLE.md 14): scene name -> law, with parameter names, units
// and ranges, validation of a scene's rheology spec, conversion to each law's device-ready
// Params, and a host-side dispatch for tools and tests.
//
// Scene names: "newtonian", "power-law", "bingham", "herschel-bulkley",
// "herschel-bulkley-papanastasiou", "bi-viscosity". Parameters are physical (Pa, Pa s^n, s,
// dimensionless); see the table in all_laws() / registry.cpp. An optional eta_max (Pa s)
// wraps the law in Clamped<Law>.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rheology/any_law.h"
#include "rheology/bi_viscosity.h"
#include "rheology/bingham.h"
#include "rheology/clamped.h"
#include "rheology/herschel_bulkley.h"
#include "rheology/herschel_bulkley_papanastasiou.h"
#include "rheology/law_id.h"
#include "rheology/newtonian.h"
#include "rheology/power_law.h"

namespace breach::rheology {


enum class Bound { positive, non_negative };  // value > 0, value >= 0

struct ParameterInfo {
  const char* name;     // as written in a scene, e.g. "tau_y"
  const char* unit;     // e.g. "Pa", "Pa s^n", "s", "-" (dimensionless)
  const char* meaning;  // e.g. "yield stress"
  Bound bound;
};

struct LawInfo {
  LawId id;
  const char* name;  // the scene name, equal to the law's static name
  std::vector<ParameterInfo> parameters;
  const char* summary;
};

// A scene's rheology: law name, its parameters by name, and an optional viscosity cap.
struct RheologySpec {
  std::string law;
  std::map<std::string, double> params;
  std::optional<double> eta_max;  // Pa s
};

const std::vector<LawInfo>& all_laws();
const LawInfo& law_info(LawId id);
// Throws std::invalid_argument listing the known names.
LawId law_id(std::string_view name);
// "tau_y [Pa], K [Pa s^n], n [-]"
std::string parameter_list(const LawInfo& info);

// Throws std::invalid_argument naming the law and the parameter, with the expected value,
// for: an unknown law, a missing or unknown parameter, a non-finite value or one out of
// single-precision range (|v| > 1e30), a value out of range (n, K, mu, mu_p, m, B > 0;
// tau_y, tau_c >= 0), and eta_max <= 0.
void validate(const RheologySpec& spec);

// Parameters of one law from a spec (validates it first; throws if the spec names another law).
template <class Law>
typename Law::Params make_params(const RheologySpec& spec);
template <> Newtonian::Params make_params<Newtonian>(const RheologySpec&);
template <> PowerLaw::Params make_params<PowerLaw>(const RheologySpec&);
template <> Bingham::Params make_params<Bingham>(const RheologySpec&);
template <> HerschelBulkley::Params make_params<HerschelBulkley>(const RheologySpec&);
template <> HerschelBulkleyPapanastasiou::Params make_params<HerschelBulkleyPapanastasiou>(const RheologySpec&);
template <> BiViscosity::Params make_params<BiViscosity>(const RheologySpec&);

// Calls f(Law{}, params) once with the compiled law the spec names: Clamped<L> with
// ClampedParams<L> when eta_max is set, else L with L::Params. This is the one place where
// a runtime name becomes a type (STYLE.md 14): call it once per stage, not per particle.
// f must return the same type for every law.
template <class F>
auto visit_law(const RheologySpec& spec, F&& f) {
  auto go = [&](auto law) {
    using L = decltype(law);
    const typename L::Params p = make_params<L>(spec);  // validates
    if (spec.eta_max) return f(Clamped<L>{}, ClampedParams<L>{p, real(*spec.eta_max)});
    return f(L{}, p);
  };
  switch (law_id(spec.law)) {
    case LawId::newtonian: return go(Newtonian{});
    case LawId::power_law: return go(PowerLaw{});
    case LawId::bingham: return go(Bingham{});
    case LawId::herschel_bulkley: return go(HerschelBulkley{});
    case LawId::herschel_bulkley_papanastasiou: return go(HerschelBulkleyPapanastasiou{});
    case LawId::bi_viscosity: return go(BiViscosity{});
  }
  throw std::logic_error("visit_law: unknown LawId");
}

// The solver's run-time form of a spec (validates it; std::invalid_argument).
AnyLaw make_any_law(const RheologySpec& spec);

// Host dispatch for tools and tests: the law's apparent (dynamic) viscosity, Pa s, and stress,
// Pa, at shear rate gamma_dot (1/s), evaluated in working precision (float) by the same
// BREACH_HD function the solver uses. Validates the spec (std::invalid_argument).
double apparent_viscosity(const RheologySpec& spec, double rate);
double stress(const RheologySpec& spec, double rate);

}  // namespace breach::rheology
