// Smoothing kernels and the equation of state (STYLE.md 15a): normalisation, gradient
// consistency, compact support, EOS round trip.
#include <gtest/gtest.h>

#include <cmath>

#include "core/kernels/cubic_spline.h"
#include "core/kernels/wendland_c2.h"
#include "core/physics/eos_tait.h"

namespace breach {
namespace {

// Sum of W over a fine lattice approximates the integral of W, which must be 1.
template <class K>
double lattice_integral(const K& k, double h, int dim) {
  const double d = h / 20;
  const int n = int(std::ceil(2 * h / d)) + 1;
  double s = 0;
  for (int i = -n; i <= n; ++i)
    for (int j = (dim == 3 ? -n : 0); j <= (dim == 3 ? n : 0); ++j)
      for (int l = -n; l <= n; ++l) {
        const double r = std::sqrt(double(i * i + j * j + l * l)) * d;
        s += k.w(real(r));
      }
  return s * std::pow(d, dim);
}

TEST(Kernels, WendlandIsNormalised) {
  for (int dim : {2, 3}) {
    const double h = 0.017;
    EXPECT_NEAR(lattice_integral(WendlandC2::make(h, dim), h, dim), 1.0, 2e-3) << "dim " << dim;
  }
}

TEST(Kernels, CubicIsNormalised) {
  for (int dim : {2, 3}) {
    const double h = 0.017;
    EXPECT_NEAR(lattice_integral(CubicSpline::make(h, dim, h / 1.3), h, dim), 1.0, 2e-3) << "dim " << dim;
  }
}

template <class K>
void expect_gradient_matches_derivative(const K& k, double h) {
  // grad W = F(r) r_vec, so dW/dr = F(r) r.
  for (double q = 0.05; q < 2.0; q += 0.05) {
    const double r = q * h, dr = 1e-4 * h;
    const double dwdr = (double(k.w(real(r + dr))) - double(k.w(real(r - dr)))) / (2 * dr);
    const double f = double(k.f(real(r))) * r;
    EXPECT_NEAR(f, dwdr, 2e-3 * std::abs(double(k.w(0))) / h) << "q = " << q;
  }
  EXPECT_EQ(k.w(real(2.0 * h)), real(0));
  EXPECT_EQ(k.w(real(2.1 * h)), real(0));
  EXPECT_EQ(k.f(real(2.1 * h)), real(0));
}

TEST(Kernels, WendlandGradientIsDerivative) { expect_gradient_matches_derivative(WendlandC2::make(0.02, 3), 0.02); }
TEST(Kernels, CubicGradientIsDerivative) { expect_gradient_matches_derivative(CubicSpline::make(0.02, 2, 0.015), 0.02); }

TEST(Kernels, WendlandConstantsMatchPhysicsMd) {
  // PHYSICS.md section 1: alpha = 0.41778/h^3 (3D), 0.557/h^2 (2D); bwen = -2.08891/h^4 (3D).
  const double h = 1.0;
  EXPECT_NEAR(WendlandC2::make(h, 3).alpha, 0.41778, 1e-5);
  EXPECT_NEAR(WendlandC2::make(h, 2).alpha, 0.557, 1e-3);
  EXPECT_NEAR(WendlandC2::make(h, 3).grad_coef, -2.08891, 1e-5);
}

TEST(Kernels, CubicTensileFactorIsOneAtDp) {
  const double h = 0.02, dp = h / 1.2;
  const CubicSpline k = CubicSpline::make(h, 3, dp);
  EXPECT_NEAR(k.tensile_factor(real(dp)), 1.0, 1e-5);
  EXPECT_LT(k.tensile_factor(real(1.5 * dp)), 1.0);
}

TEST(Eos, TaitRoundTripAndReference) {
  const TaitEos e = TaitEos::make(1000.0, 24.3, 7.0);
  EXPECT_FLOAT_EQ(e.pressure(1000.0f), 0.0f);
  EXPECT_NEAR(e.b, 24.3 * 24.3 * 1000.0 / 7.0, 1e-2);
  for (double p : {-5000.0, 0.0, 100.0, 1471.5, 20000.0})
    EXPECT_NEAR(e.pressure(e.density(real(p))), p, 1e-3 * std::max(1.0, std::abs(p)) + 0.5) << p;
  // Small compressions: p ~ c0^2 (rho - rho0).
  EXPECT_NEAR(e.pressure(1001.0f), 24.3 * 24.3 * 1.0, 0.01 * 24.3 * 24.3);
  const TaitEos g5 = TaitEos::make(1000.0, 10.0, 5.0);  // a non-default exponent takes powf
  EXPECT_NEAR(g5.pressure(1010.0f), 100.0 * 1000.0 / 5.0 * (std::pow(1.01, 5) - 1), 0.05);
}

// A background pressure shifts the pressure at every density by p_b and nothing else; the
// inverse stays the inverse (the hydrostatic start, the ghosts' pressure extrapolation).
TEST(Eos, BackgroundPressureShiftsEveryPressure) {
  const TaitEos e = TaitEos::make(1000.0, 1.5, 7.0);
  const TaitEos pb = TaitEos::make(1000.0, 1.5, 7.0, 200.0);
  for (real rho : {990.0f, 1000.0f, 1003.0f, 1020.0f}) {
    EXPECT_NEAR(pb.pressure(rho) - e.pressure(rho), 200.0, 1e-3) << rho;
    EXPECT_NEAR(pb.density(pb.pressure(rho)), rho, 1e-3) << rho;
  }
  EXPECT_FLOAT_EQ(pb.density(200.0f), 1000.0f);
}

}  // namespace
}  // namespace breach
