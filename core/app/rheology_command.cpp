// Breach: `breach rheology fit` and `breach rheology curve` (see rheology_command.h).
#include "core/app/rheology_command.h"

#include <fmt/core.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "rheology/flow_curve_fit.h"
#include "rheology/registry.h"

namespace breach {

namespace {

namespace fs = std::filesystem;
using namespace breach::rheology;

struct RheologyOptions {
  std::string file;
  std::string law;
  std::vector<std::string> params;
  double eta_max = 0;  // 0: not given
  double rate_min = 1e-3, rate_max = 1e3;
  int points = 200;
  std::string out;
  bool no_plot = false;
  std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
};

// The cap of the "clamped" column when --eta-max is not given.
constexpr double kDefaultEtaMax = 1000.0;  // Pa s

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int run_fit(const RheologyOptions& o) {
  FlowCurve curve;
  FlowCurveFit fit;
  try {
    curve = read_flow_curve(o.file);
    fit = fit_flow_curve(curve, fit_law_from_name(o.law));
  } catch (const std::exception& e) {
    throw BadInput(e.what());
  }
  double lo = curve.rate.front(), hi = curve.rate.front();
  for (double g : curve.rate) lo = std::min(lo, g), hi = std::max(hi, g);
  fmt::print("flow curve {}: {} points, shear rate {:.4g} .. {:.4g} 1/s\n", o.file, fit.points, lo, hi);
  fmt::print("fit {} (least squares on stress; standard uncertainties from s^2 (J^T J)^-1):\n", fit_law_name(fit.law));
  std::string args;
  for (const FittedParameter& p : fit.parameters) {
    const std::string unit = p.unit == "-" ? "(dimensionless)" : p.unit;
    fmt::print("  {:<6} = {:.6g} +/- {:.2g} {}\n", p.name, p.value, p.uncertainty, unit);
    args += fmt::format(" --param {}={:.6g}", p.name, p.value);
  }
  fmt::print("  residual RMS = {:.4g} Pa ({} iterations{})\n", fit.residual_rms, fit.iterations,
             fit.converged ? "" : ", NOT converged");
  for (const FittedParameter& p : fit.parameters)
    if ((p.name == "tau_y" && p.value < 0) || ((p.name == "K" || p.name == "n" || p.name == "mu_p") && p.value <= 0))
      fmt::print(stderr, "warning: fitted {} = {:.6g} is outside the law's range\n", p.name, p.value);
  fmt::print("curve: breach rheology curve --law {}{} --out DIR\n", fit_law_name(fit.law), args);
  return 0;
}

RheologySpec spec_from(const RheologyOptions& o) {
  RheologySpec s;
  s.law = o.law;
  for (const std::string& kv : o.params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw BadInput(fmt::format("--param '{}': expected NAME=VALUE, e.g. tau_y=57.12", kv));
    const std::string name = kv.substr(0, eq), text = kv.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') throw BadInput(fmt::format("--param '{}': '{}' is not a number", kv, text));
    if (s.params.count(name)) throw BadInput(fmt::format("--param {} given twice", name));
    s.params[name] = v;
  }
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }
  return s;
}

struct Column {
  std::string label;  // becomes eta_<label>_Pa_s and stress_<label>_Pa
  RheologySpec spec;
};

std::string label_of(const std::string& law) {
  std::string s = law;
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
}

// The law and its regularised variants "where meaningful".
std::vector<Column> columns_for(const RheologySpec& s, double eta_max) {
  std::vector<Column> cols{{label_of(s.law), s}};
  const auto p = [&](const char* k) { return s.params.at(k); };
  const LawId id = law_id(s.law);
  // tau_y, K, n of the HB family member the variants are built from.
  double tau_y = 0, K = 0, n = 1;
  bool yield_family = true;
  switch (id) {
    case LawId::bingham: tau_y = p("tau_y"), K = p("mu_p"), n = 1; break;
    case LawId::herschel_bulkley: tau_y = p("tau_y"), K = p("K"), n = p("n"); break;
    case LawId::herschel_bulkley_papanastasiou:
      tau_y = p("tau_y"), K = p("K"), n = p("n");
      cols.push_back({"herschel_bulkley", {"herschel-bulkley", {{"tau_y", tau_y}, {"K", K}, {"n", n}}, {}}});
      yield_family = false;
      break;
    case LawId::bi_viscosity: {
      const HerschelBulkley::Params hb = herschel_bulkley_of_upper_branch(make_params<BiViscosity>(s));
      cols.push_back({"herschel_bulkley_of_upper_branch",
                      {"herschel-bulkley", {{"tau_y", hb.tau_y}, {"K", hb.K}, {"n", hb.n}}, {}}});
      yield_family = false;
      break;
    }
    default: yield_family = false;
  }
  if (yield_family) {
    if (id == LawId::bingham)
      cols.push_back({"herschel_bulkley", {"herschel-bulkley", {{"tau_y", tau_y}, {"K", K}, {"n", n}}, {}}});
    for (double m : {10.0, 100.0, 1000.0})
      cols.push_back({fmt::format("hbp_m{:g}", m),
                      {"herschel-bulkley-papanastasiou", {{"tau_y", tau_y}, {"K", K}, {"n", n}, {"m", m}}, {}}});
    const HerschelBulkley::Params hb{real(tau_y), real(K), real(n)};
    for (double B : {0.005, 0.05}) {
      const BiViscosity::Params bv = bi_viscosity_from_herschel_bulkley(hb, real(B));
      cols.push_back({fmt::format("bi_viscosity_B{:g}", B),
                      {"bi-viscosity", {{"tau_c", bv.tau_c}, {"K", bv.K}, {"n", bv.n}, {"B", B}}, {}}});
    }
    if (n != 1)  // the paper's entry: HB K used as the |D| consistency (bi_viscosity.h)
      cols.push_back({"bi_viscosity_B0.005_paper_literal_K",
                      {"bi-viscosity", {{"tau_c", tau_y}, {"K", K}, {"n", n}, {"B", 0.005}}, {}}});
  }
  if (id != LawId::newtonian) {
    RheologySpec c = s;
    c.eta_max = eta_max;
    cols.push_back({fmt::format("clamped_eta_max{:g}", eta_max), c});
  }
  return cols;
}

int run_curve(const RheologyOptions& o) {
  const RheologySpec spec = spec_from(o);
  if (!(o.rate_min > 0) || !(o.rate_max > o.rate_min) || !std::isfinite(o.rate_max))
    throw BadInput(fmt::format("expected 0 < --rate-min < --rate-max, got {} and {}", o.rate_min, o.rate_max));
  if (o.points < 2) throw BadInput(fmt::format("--points must be >= 2, got {}", o.points));
  const double eta_max = o.eta_max > 0 ? o.eta_max : kDefaultEtaMax;
  if (!(eta_max > 0) || !std::isfinite(eta_max)) throw BadInput("--eta-max must be a finite number > 0");
  const std::vector<Column> cols = columns_for(spec, eta_max);

  fs::create_directories(o.out);
  const fs::path csv = fs::path(o.out) / "curve.csv";
  std::ofstream f(csv);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot write", csv.string()));
  std::string params;
  for (const auto& [k, v] : spec.params) params += fmt::format(" {}={:g}", k, v);
  f << fmt::format("# generated by `breach rheology curve` from the law {} ({}); not measured data\n", spec.law,
                   params.empty() ? "" : params.substr(1));
  f << "# columns: eta_<variant>_Pa_s = apparent (dynamic) viscosity, stress_<variant>_Pa = eta * rate;\n"
       "# rate = sqrt(2 D:D). hbp_m<M>: Papanastasiou with m = M s; bi_viscosity_B<B>: eq. 10 with K = K_HB 2^(n-1)\n"
       "# (upper branch = HB); *_paper_literal_K: K_HB entered unchanged, as the paper did; clamped_eta_max<X>: cap X Pa s.\n";
  f << "shear_rate_1_s";
  for (const Column& c : cols) f << ",eta_" << c.label << "_Pa_s,stress_" << c.label << "_Pa";
  f << "\n";
  for (int i = 0; i < o.points; ++i) {
    const double g = o.rate_min * std::pow(o.rate_max / o.rate_min, double(i) / (o.points - 1));
    f << fmt::format("{:.8g}", g);
    for (const Column& c : cols) f << fmt::format(",{:.8g},{:.8g}", apparent_viscosity(c.spec, g), stress(c.spec, g));
    f << "\n";
  }
  f.close();
  if (!f) throw std::runtime_error(fmt::format("{}: write failed", csv.string()));
  fmt::print("{}\n", csv.string());
  if (o.no_plot) return 0;

  const fs::path png = fs::path(o.out) / "curve.png";
  const std::string script = std::string(BREACH_SOURCE_DIR) + "/rheology/scripts/plot_curve.py";
  const std::string cmd = fmt::format("\"{}\" \"{}\" \"{}\" -o \"{}\" --title \"{}{}\"", o.python, script,
                                      csv.string(), png.string(), spec.law, params);
  if (std::system(cmd.c_str()) != 0) {
    fmt::print(stderr, "error: plotting failed ({}); {} was written\n", cmd, csv.string());
    return 1;
  }
  fmt::print("{}\n", png.string());
  return 0;
}

// Runs one command, turning exceptions into messages and exit codes.
template <class F>
void guarded(int& exit_code, F&& f) {
  try {
    exit_code = f();
  } catch (const BadInput& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    exit_code = 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    exit_code = 1;
  }
}

}  // namespace

void add_rheology_commands(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RheologyOptions>();
  auto* rh = app.add_subcommand("rheology", "Viscosity laws: fit a flow curve, tabulate and plot a law");
  rh->require_subcommand(1);

  auto* fit = rh->add_subcommand("fit", "Fit a law to a flow curve CSV (shear rate 1/s, stress Pa)");
  fit->add_option("flowcurve", o->file, "Flow-curve CSV: '#' provenance lines, a header, rows rate,stress")->required();
  fit->add_option("--law", o->law, "herschel-bulkley | bingham | power-law")
      ->required()
      ->check(CLI::IsMember({"herschel-bulkley", "bingham", "power-law"}));
  fit->callback([o, &exit_code] { guarded(exit_code, [&] { return run_fit(*o); }); });

  std::vector<std::string> names;
  for (const LawInfo& l : all_laws()) names.emplace_back(l.name);
  auto* curve = rh->add_subcommand("curve", "Write DIR/curve.csv and DIR/curve.png: viscosity and stress against rate");
  curve->add_option("--law", o->law, "Law name")->required()->check(CLI::IsMember(names));
  curve->add_option("--param", o->params, "Law parameter NAME=VALUE in Pa, Pa s^n, s (repeatable)");
  curve->add_option("--eta-max", o->eta_max, "Cap of the clamped variant, Pa s (default 1000)");
  curve->add_option("--rate-min", o->rate_min, "Smallest shear rate, 1/s (default 1e-3)");
  curve->add_option("--rate-max", o->rate_max, "Largest shear rate, 1/s (default 1e3)");
  curve->add_option("--points", o->points, "Number of log-spaced rates (default 200)");
  curve->add_option("--out", o->out, "Output directory")->required();
  curve->add_flag("--no-plot", o->no_plot, "Write curve.csv only");
  curve->add_option("--python", o->python, "Python interpreter with matplotlib (default /usr/bin/python3)");
  curve->callback([o, &exit_code] { guarded(exit_code, [&] { return run_curve(*o); }); });
}

}  // namespace breach
