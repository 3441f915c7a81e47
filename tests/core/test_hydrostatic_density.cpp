// Fourtakas' hydrostatic density difference (core/physics/hydrostatic_density.h): the series
// against the exact value in double precision, across the exponents and heights scenes use,
// and the powf branch beyond the series' range.
#include <gtest/gtest.h>

#include <cmath>

#include "core/physics/hydrostatic_density.h"

namespace breach {
namespace {

double exact(double rho0, double a, double gamma, double dz) {
  return rho0 * std::expm1(std::log1p(a * dz) / gamma);  // no cancellation
}

// Within the series' range the value is exact to single precision (a few ulp of rho_h), where
// the former powf(1 + x, 1/gamma) - 1 lost the bits of x that 1 + x rounds away.
TEST(HydrostaticDensity, SeriesIsExactToSinglePrecision) {
  for (double gamma : {1.0, 1.4, 7.0, 10.0}) {
    for (double c0 : {10.0, 24.14, 60.0}) {
      const double rho0 = 1000, g = 9.81, b = c0 * c0 * rho0 / gamma, a = rho0 * g / b;
      const HydrostaticDensity h = HydrostaticDensity::make(rho0, a, gamma);
      ASSERT_GT(h.x_max, 0.004) << "gamma " << gamma;
      double worst_series = 0, worst_pow = 0;
      for (int s = -200; s <= 200; ++s) {
        if (s == 0) continue;
        const double dz = s * 0.02 / 200;  // +-2 cm: a kernel support at dp 5.7 mm
        if (std::abs(a * dz) > h.x_max) continue;  // the powf branch (next test)
        const double want = exact(rho0, a, gamma, dz);
        const double got = h(real(dz));
        const float x = float(a * dz);
        const double old = rho0 * (std::pow(1.0f + x, float(1 / gamma)) - 1.0f);
        worst_series = std::max(worst_series, std::abs(got - want) / std::abs(want));
        worst_pow = std::max(worst_pow, std::abs(old - want) / std::abs(want));
      }
      EXPECT_LT(worst_series, 5e-7) << "gamma " << gamma << " c0 " << c0;
      // The series is the more accurate evaluation (pow's cancellation: > 1e-5 somewhere).
      EXPECT_LT(worst_series * 10, worst_pow) << "gamma " << gamma << " c0 " << c0;
    }
  }
}

// Beyond the range the powf branch takes over: the two branches meet at x_max, and a large
// height (a coarse scene, or a slow c0) still gets the exact curvature.
TEST(HydrostaticDensity, PowBranchBeyondTheSeriesRange) {
  const double rho0 = 1000, gamma = 7, c0 = 3, g = 9.81, a = rho0 * g / (c0 * c0 * rho0 / gamma);
  const HydrostaticDensity h = HydrostaticDensity::make(rho0, a, gamma);
  const double dz_edge = h.x_max / a;
  const double below = h(real(dz_edge * (1 - 1e-6))), above = h(real(dz_edge * (1 + 1e-6)));
  EXPECT_NEAR(below, above, 1e-4 * std::abs(below));
  for (double dz : {0.02, -0.02, 0.05, -0.05}) {
    ASSERT_GT(std::abs(a * dz), h.x_max);
    EXPECT_NEAR(h(real(dz)), exact(rho0, a, gamma, dz), 2e-5 * std::abs(exact(rho0, a, gamma, dz))) << dz;
  }
}

}  // namespace
}  // namespace breach
