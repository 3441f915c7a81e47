// Breach: least-squares fit of a viscoplastic law to a rheometer flow curve.
//
// Flow-curve CSV: lines starting with '#' are provenance (kept, not parsed), blank lines are
// skipped, the first other line is a header naming two columns, then one row per point:
// shear rate (1/s, > 0), shear stress (Pa), comma-separated. Every problem (missing file,
// no header, malformed row, non-finite value, non-positive rate, too few points) throws
// std::runtime_error "FILE:LINE: what is wrong".
//
// The fit minimises sum (tau_model(rate_i) - tau_i)^2 (absolute stress residuals, Pa) over
//   herschel-bulkley  tau = tau_y + K rate^n     (tau_y, K, n)
//   bingham           tau = tau_y + mu_p rate    (tau_y, mu_p)
//   power-law         tau = K rate^n             (K, n)
// by Levenberg-Marquardt (Marquardt 1963) on Eigen matrices with an analytic Jacobian,
// started from a linear least-squares solution (for HB: the best tau_y, K over a grid of n).
// Standard uncertainties: sqrt of the diagonal of s^2 (J^T J)^-1, s^2 = SSR / (N - p), at the
// optimum (the usual asymptotic estimate; it assumes independent errors of equal variance).
// The fit is unconstrained: a negative tau_y, say, is reported as found (the caller may warn).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "rheology/registry.h"

namespace breach::rheology {

enum class FitLaw { herschel_bulkley, bingham, power_law };

// "herschel-bulkley", "bingham", "power-law"; throws std::invalid_argument otherwise.
FitLaw fit_law_from_name(std::string_view name);
const char* fit_law_name(FitLaw law);

struct FlowCurve {
  std::string file;                     // as given to read_flow_curve ("" when built in memory)
  std::vector<std::string> provenance;  // the '#' lines, without the '#'
  std::string rate_column, stress_column;
  std::vector<double> rate;    // 1/s
  std::vector<double> stress;  // Pa
  std::vector<int> line;       // 1-based line of each point in the file
};

FlowCurve read_flow_curve(const std::string& path);

struct FittedParameter {
  std::string name;  // as in the registry: tau_y, K, n, mu_p
  std::string unit;
  double value;
  double uncertainty;  // standard uncertainty (1 sigma); NaN when J^T J is singular
};

struct FlowCurveFit {
  FitLaw law;
  std::vector<FittedParameter> parameters;
  double residual_rms;  // sqrt(SSR / N), Pa
  std::size_t points;
  int iterations;
  bool converged;

  double value(std::string_view name) const;        // throws std::out_of_range
  double uncertainty(std::string_view name) const;  // throws std::out_of_range
  RheologySpec spec() const;                        // the fitted law as a registry spec
};

// Throws std::runtime_error naming the file (and its last data line) when the curve has
// fewer than (number of parameters + 2) points or no finite solution is found.
FlowCurveFit fit_flow_curve(const FlowCurve& curve, FitLaw law);

}  // namespace breach::rheology
