// Breach: the rheology registry (see registry.h). One entry per law: adding a law is one
// entry in kLaws, one make_params specialisation and one case in visit_law.
#include "rheology/registry.h"

#include <cmath>
#include <fmt/core.h>

namespace breach::rheology {

namespace {

const std::vector<LawInfo>& table() {
  static const std::vector<LawInfo> kLaws = {
      {LawId::newtonian, Newtonian::name, {{"mu", "Pa s", "dynamic viscosity", Bound::positive}},
       "eta = mu"},
      {LawId::power_law, PowerLaw::name,
       {{"K", "Pa s^n", "consistency", Bound::positive}, {"n", "-", "flow index", Bound::positive}},
       "eta = K rate^(n-1)"},
      {LawId::bingham, Bingham::name,
       {{"tau_y", "Pa", "yield stress", Bound::non_negative}, {"mu_p", "Pa s", "plastic viscosity", Bound::positive}},
       "eta = tau_y/rate + mu_p"},
      {LawId::herschel_bulkley, HerschelBulkley::name,
       {{"tau_y", "Pa", "yield stress", Bound::non_negative},
        {"K", "Pa s^n", "consistency", Bound::positive},
        {"n", "-", "flow index", Bound::positive}},
       "eta = tau_y/rate + K rate^(n-1)"},
      {LawId::herschel_bulkley_papanastasiou, HerschelBulkleyPapanastasiou::name,
       {{"tau_y", "Pa", "yield stress", Bound::non_negative},
        {"K", "Pa s^n", "consistency", Bound::positive},
        {"n", "-", "flow index", Bound::positive},
        {"m", "s", "Papanastasiou regularisation time", Bound::positive}},
       "eta = tau_y (1 - exp(-m rate))/rate + K rate^(n-1)"},
      {LawId::bi_viscosity, BiViscosity::name,
       {{"tau_c", "Pa", "switch stress (DualSPHysics tau_max)", Bound::non_negative},
        {"K", "Pa s^n", "consistency multiplying |D|^(n-1), |D| = rate/2", Bound::positive},
        {"n", "-", "flow index", Bound::positive},
        {"B", "-", "bi-viscosity factor (DualSPHysics Bi_multi)", Bound::positive}},
       "|D| = rate/2; eta = K (B+1) for |D| <= tau_c/(2 K B), else tau_c/(2|D|) + K |D|^(n-1)"},
  };
  return kLaws;
}

std::string law_names() {
  std::string s;
  for (const LawInfo& l : table()) s += (s.empty() ? "" : ", ") + std::string(l.name);
  return s;
}

const char* bound_text(Bound b) { return b == Bound::positive ? "> 0" : ">= 0"; }

std::string unit_text(const char* unit) {
  return std::string(unit) == "-" ? std::string("dimensionless") : std::string(unit);
}

// The validated parameter value (validate() has run).
real get(const RheologySpec& spec, const char* name) { return real(spec.params.at(name)); }

template <class Law>
void check_law(const RheologySpec& spec) {
  validate(spec);
  if (spec.law != Law::name)
    throw std::invalid_argument(
        fmt::format("rheology \"{}\": asked for the parameters of \"{}\"", spec.law, Law::name));
}

}  // namespace

const std::vector<LawInfo>& all_laws() { return table(); }

const LawInfo& law_info(LawId id) {
  for (const LawInfo& l : table())
    if (l.id == id) return l;
  throw std::logic_error("law_info: unknown LawId");
}

LawId law_id(std::string_view name) {
  for (const LawInfo& l : table())
    if (name == l.name) return l.id;
  throw std::invalid_argument(fmt::format("unknown rheology \"{}\"; expected one of: {}", name, law_names()));
}

std::string parameter_list(const LawInfo& info) {
  std::string s;
  for (const ParameterInfo& p : info.parameters)
    s += fmt::format("{}{} [{}]", s.empty() ? "" : ", ", p.name, p.unit);
  return s;
}

void validate(const RheologySpec& spec) {
  const LawInfo& info = law_info(law_id(spec.law));
  for (const auto& [key, value] : spec.params) {
    bool known = false;
    for (const ParameterInfo& p : info.parameters) known = known || key == p.name;
    if (!known)
      throw std::invalid_argument(fmt::format("rheology \"{}\": unknown parameter '{}'; expected parameters: {}",
                                              spec.law, key, parameter_list(info)));
  }
  for (const ParameterInfo& p : info.parameters) {
    const auto it = spec.params.find(p.name);
    if (it == spec.params.end())
      throw std::invalid_argument(fmt::format("rheology \"{}\": missing parameter '{}' ({}, {}); expected parameters: {}",
                                              spec.law, p.name, p.meaning, unit_text(p.unit), parameter_list(info)));
    const double v = it->second;
    const char* problem = !std::isfinite(v)                                     ? "is not a finite number"
                          : std::fabs(v) > 1e30                                 ? "is too large for single precision (1e30)"
                          : (p.bound == Bound::positive ? !(v > 0) : !(v >= 0)) ? "is out of range"
                                                                                : nullptr;
    if (problem)
      throw std::invalid_argument(fmt::format("rheology \"{}\": parameter '{}' = {} {}; expected {} {} ({}, {})", spec.law,
                                              p.name, v, problem, p.name, bound_text(p.bound), p.meaning,
                                              unit_text(p.unit)));
  }
  if (spec.eta_max) {
    const double v = *spec.eta_max;
    if (!(std::isfinite(v) && v > 0 && v <= 1e30))
      throw std::invalid_argument(fmt::format(
          "rheology \"{}\": eta_max = {} is out of range; expected a finite eta_max > 0 (maximum viscosity, Pa s)",
          spec.law, v));
  }
}

template <>
Newtonian::Params make_params<Newtonian>(const RheologySpec& s) {
  check_law<Newtonian>(s);
  return {get(s, "mu")};
}
template <>
PowerLaw::Params make_params<PowerLaw>(const RheologySpec& s) {
  check_law<PowerLaw>(s);
  return {get(s, "K"), get(s, "n")};
}
template <>
Bingham::Params make_params<Bingham>(const RheologySpec& s) {
  check_law<Bingham>(s);
  return {get(s, "tau_y"), get(s, "mu_p")};
}
template <>
HerschelBulkley::Params make_params<HerschelBulkley>(const RheologySpec& s) {
  check_law<HerschelBulkley>(s);
  return {get(s, "tau_y"), get(s, "K"), get(s, "n")};
}
template <>
HerschelBulkleyPapanastasiou::Params make_params<HerschelBulkleyPapanastasiou>(const RheologySpec& s) {
  check_law<HerschelBulkleyPapanastasiou>(s);
  return {get(s, "tau_y"), get(s, "K"), get(s, "n"), get(s, "m")};
}
template <>
BiViscosity::Params make_params<BiViscosity>(const RheologySpec& s) {
  check_law<BiViscosity>(s);
  return {get(s, "tau_c"), get(s, "K"), get(s, "n"), get(s, "B")};
}

AnyLaw make_any_law(const RheologySpec& spec) {
  validate(spec);
  AnyLaw a;
  a.id = law_id(spec.law);
  a.clamped = spec.eta_max.has_value();
  a.eta_max = a.clamped ? real(*spec.eta_max) : real(0);
  switch (a.id) {
    case LawId::newtonian: a.newtonian = make_params<Newtonian>(spec); break;
    case LawId::power_law: a.power_law = make_params<PowerLaw>(spec); break;
    case LawId::bingham: a.bingham = make_params<Bingham>(spec); break;
    case LawId::herschel_bulkley: a.herschel_bulkley = make_params<HerschelBulkley>(spec); break;
    case LawId::herschel_bulkley_papanastasiou: a.hbp = make_params<HerschelBulkleyPapanastasiou>(spec); break;
    case LawId::bi_viscosity: a.bi_viscosity = make_params<BiViscosity>(spec); break;
  }
  return a;
}

double apparent_viscosity(const RheologySpec& spec, double rate) {
  return visit_law(spec, [rate](auto law, const auto& p) { return double(decltype(law)::apparent_viscosity(real(rate), p)); });
}

double stress(const RheologySpec& spec, double rate) {
  return visit_law(spec, [rate](auto law, const auto& p) { return double(decltype(law)::stress(real(rate), p)); });
}

}  // namespace breach::rheology
