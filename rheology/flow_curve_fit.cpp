// Breach: flow-curve reader and Levenberg-Marquardt fit (see flow_curve_fit.h).
#include "rheology/flow_curve_fit.h"

#include <Eigen/Dense>
#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace breach::rheology {

namespace {

std::string_view trim(std::string_view s) {
  const auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && ws(s.front())) s.remove_prefix(1);
  while (!s.empty() && ws(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_commas(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == ',') {
      out.push_back(trim(s.substr(start, i - start)));
      start = i + 1;
    }
  return out;
}

// A whole field as a double (also "inf", "nan"); false if it is not one number.
bool parse_double(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Model, Jacobian and parameter table of one law.
struct Model {
  FitLaw law;
  int n_params() const { return law == FitLaw::herschel_bulkley ? 3 : 2; }
  double value(const Eigen::VectorXd& p, double g) const {
    switch (law) {
      case FitLaw::herschel_bulkley: return p[0] + p[1] * std::pow(g, p[2]);
      case FitLaw::bingham: return p[0] + p[1] * g;
      case FitLaw::power_law: return p[0] * std::pow(g, p[1]);
    }
    return 0;
  }
  void gradient(const Eigen::VectorXd& p, double g, Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row) const {
    switch (law) {
      case FitLaw::herschel_bulkley: {
        const double gn = std::pow(g, p[2]);
        row << 1.0, gn, p[1] * gn * std::log(g);
        break;
      }
      case FitLaw::bingham: row << 1.0, g; break;
      case FitLaw::power_law: {
        const double gn = std::pow(g, p[1]);
        row << gn, p[0] * gn * std::log(g);
        break;
      }
    }
  }
};

struct ParamName {
  const char* name;
  const char* unit;
};

std::vector<ParamName> param_names(FitLaw law) {
  switch (law) {
    case FitLaw::herschel_bulkley: return {{"tau_y", "Pa"}, {"K", "Pa s^n"}, {"n", "-"}};
    case FitLaw::bingham: return {{"tau_y", "Pa"}, {"mu_p", "Pa s"}};
    case FitLaw::power_law: return {{"K", "Pa s^n"}, {"n", "-"}};
  }
  return {};
}

// Linear least squares tau = a + b x (with_intercept) or tau = b x; returns SSR.
double linear_fit(const std::vector<double>& x, const std::vector<double>& y, bool with_intercept, double& a, double& b) {
  const int n = int(x.size());
  Eigen::MatrixXd A(n, with_intercept ? 2 : 1);
  Eigen::VectorXd Y(n);
  for (int i = 0; i < n; ++i) {
    if (with_intercept) A.row(i) << 1.0, x[i];
    else A(i, 0) = x[i];
    Y[i] = y[i];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(Y);
  a = with_intercept ? c[0] : 0.0;
  b = with_intercept ? c[1] : c[0];
  return (A * c - Y).squaredNorm();
}

Eigen::VectorXd initial_guess(const FlowCurve& c, FitLaw law) {
  const std::size_t n = c.rate.size();
  Eigen::VectorXd p(law == FitLaw::herschel_bulkley ? 3 : 2);
  if (law == FitLaw::bingham) {
    double a, b;
    linear_fit(c.rate, c.stress, true, a, b);
    p << a, b;
  } else if (law == FitLaw::herschel_bulkley) {
    double best = std::numeric_limits<double>::infinity();
    std::vector<double> x(n);
    for (double e = 0.05; e <= 2.0001; e += 0.01) {
      for (std::size_t i = 0; i < n; ++i) x[i] = std::pow(c.rate[i], e);
      double a, b;
      const double ssr = linear_fit(x, c.stress, true, a, b);
      if (ssr < best && b > 0) {
        best = ssr;
        p << a, b, e;
      }
    }
    if (!std::isfinite(best)) p << 0.0, 1.0, 1.0;
  } else {
    // log tau = log K + n log rate over the points with tau > 0.
    std::vector<double> lx, ly;
    for (std::size_t i = 0; i < n; ++i)
      if (c.stress[i] > 0) {
        lx.push_back(std::log(c.rate[i]));
        ly.push_back(std::log(c.stress[i]));
      }
    if (lx.size() >= 2) {
      double a, b;
      linear_fit(lx, ly, true, a, b);
      p << std::exp(a), b;
    } else {
      p << 1.0, 1.0;
    }
  }
  return p;
}

}  // namespace

FitLaw fit_law_from_name(std::string_view name) {
  if (name == "herschel-bulkley") return FitLaw::herschel_bulkley;
  if (name == "bingham") return FitLaw::bingham;
  if (name == "power-law") return FitLaw::power_law;
  throw std::invalid_argument(
      fmt::format("cannot fit law \"{}\"; expected one of: herschel-bulkley, bingham, power-law", name));
}

const char* fit_law_name(FitLaw law) {
  switch (law) {
    case FitLaw::herschel_bulkley: return HerschelBulkley::name;
    case FitLaw::bingham: return Bingham::name;
    case FitLaw::power_law: return PowerLaw::name;
  }
  return "";
}

FlowCurve read_flow_curve(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open the flow-curve file", path));
  FlowCurve c;
  c.file = path;
  std::string raw;
  int lineno = 0;
  bool have_header = false;
  const auto fail = [&](const std::string& what) { return std::runtime_error(fmt::format("{}:{}: {}", path, lineno, what)); };
  while (std::getline(in, raw)) {
    ++lineno;
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    if (line.front() == '#') {
      c.provenance.emplace_back(trim(line.substr(1)));
      continue;
    }
    const std::vector<std::string_view> f = split_commas(line);
    if (!have_header) {
      double v0, v1;
      if (f.size() >= 2 && parse_double(f[0], v0) && parse_double(f[1], v1))
        throw fail("expected a header line naming the two columns (e.g. shear_rate_1_s,stress_Pa) before the data");
      if (f.size() != 2 || f[0].empty() || f[1].empty())
        throw fail(fmt::format("the header must name exactly two columns (shear rate 1/s, stress Pa); found {}", f.size()));
      c.rate_column = f[0];
      c.stress_column = f[1];
      have_header = true;
      continue;
    }
    if (f.size() != 2)
      throw fail(fmt::format("expected 2 comma-separated values (shear rate 1/s, stress Pa), found {}: '{}'", f.size(),
                             line));
    double rate, tau;
    if (!parse_double(f[0], rate)) throw fail(fmt::format("shear rate '{}' is not a number", f[0]));
    if (!parse_double(f[1], tau)) throw fail(fmt::format("stress '{}' is not a number", f[1]));
    if (!std::isfinite(rate) || !std::isfinite(tau)) throw fail(fmt::format("non-finite value in '{}'", line));
    if (!(rate > 0)) throw fail(fmt::format("shear rate {} must be > 0 (1/s)", rate));
    c.rate.push_back(rate);
    c.stress.push_back(tau);
    c.line.push_back(lineno);
  }
  if (!have_header) throw fail("no header line and no data (expected: header, then rows 'shear rate 1/s, stress Pa')");
  return c;
}

double FlowCurveFit::value(std::string_view name) const {
  for (const FittedParameter& p : parameters)
    if (p.name == name) return p.value;
  throw std::out_of_range(fmt::format("no fitted parameter '{}'", name));
}

double FlowCurveFit::uncertainty(std::string_view name) const {
  for (const FittedParameter& p : parameters)
    if (p.name == name) return p.uncertainty;
  throw std::out_of_range(fmt::format("no fitted parameter '{}'", name));
}

RheologySpec FlowCurveFit::spec() const {
  RheologySpec s;
  s.law = fit_law_name(law);
  for (const FittedParameter& p : parameters) s.params[p.name] = p.value;
  return s;
}

FlowCurveFit fit_flow_curve(const FlowCurve& c, FitLaw law) {
  const Model model{law};
  const int np = model.n_params();
  const int n = int(c.rate.size());
  const std::string where = c.file.empty() ? std::string("flow curve")
                                           : fmt::format("{}:{}", c.file, c.line.empty() ? 0 : c.line.back());
  if (n < np + 2)
    throw std::runtime_error(fmt::format("{}: only {} data point(s); fitting {} ({} parameters) needs at least {}", where,
                                         n, fit_law_name(law), np, np + 2));

  Eigen::VectorXd p = initial_guess(c, law);
  const auto residuals = [&](const Eigen::VectorXd& q) {
    Eigen::VectorXd r(n);
    for (int i = 0; i < n; ++i) r[i] = model.value(q, c.rate[i]) - c.stress[i];
    return r;
  };
  const auto jacobian = [&](const Eigen::VectorXd& q) {
    Eigen::MatrixXd J(n, np);
    for (int i = 0; i < n; ++i) model.gradient(q, c.rate[i], J.row(i));
    return J;
  };

  Eigen::VectorXd r = residuals(p);
  double ssr = r.squaredNorm();
  double lambda = 1e-3;
  bool converged = false;
  int it = 0;
  for (; it < 500 && !converged; ++it) {
    const Eigen::MatrixXd J = jacobian(p);
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    while (lambda < 1e16) {
      Eigen::MatrixXd A = JtJ;
      A.diagonal() += lambda * JtJ.diagonal().cwiseMax(1e-300);
      const Eigen::VectorXd step = A.ldlt().solve(-g);
      const Eigen::VectorXd q = p + step;
      const Eigen::VectorXd rq = residuals(q);
      const double ssr_q = rq.squaredNorm();
      if (step.allFinite() && std::isfinite(ssr_q) && ssr_q <= ssr) {
        const bool tiny_step = step.norm() <= 1e-12 * (p.norm() + 1e-12);
        const bool tiny_gain = ssr - ssr_q <= 1e-15 * ssr;
        p = q;
        r = rq;
        ssr = ssr_q;
        lambda = std::max(lambda / 10, 1e-12);
        improved = true;
        converged = tiny_step || tiny_gain || ssr == 0;
        break;
      }
      lambda *= 10;
    }
    if (!improved) converged = true;  // no downhill step left: at the minimum to round-off
  }
  if (!p.allFinite() || !std::isfinite(ssr))
    throw std::runtime_error(fmt::format("{}: the {} fit found no finite solution", where, fit_law_name(law)));

  const Eigen::MatrixXd J = jacobian(p);
  const double s2 = ssr / double(n - np);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(J.transpose() * J);
  Eigen::VectorXd sigma = Eigen::VectorXd::Constant(np, std::numeric_limits<double>::quiet_NaN());
  if (lu.isInvertible()) sigma = (s2 * lu.inverse()).diagonal().cwiseMax(0.0).cwiseSqrt();

  FlowCurveFit fit;
  fit.law = law;
  const std::vector<ParamName> names = param_names(law);
  for (int k = 0; k < np; ++k) fit.parameters.push_back({names[k].name, names[k].unit, p[k], sigma[k]});
  fit.residual_rms = std::sqrt(ssr / n);
  fit.points = std::size_t(n);
  fit.iterations = it;
  fit.converged = converged;
  return fit;
}

}  // namespace breach::rheology
