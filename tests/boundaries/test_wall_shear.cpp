// The law of the wall of the wall-shear model (boundaries/wall_shear/wall_shear.h): Spalding's
// formula inverted for u+ at a given Re_y = U y / nu, against the formula itself evaluated in
// double precision, and its two limits (the viscous sublayer's tau_w = mu U / y, the log law
// u+ = ln(y+) / kappa + B). The discretisation is tested on a flow: the Nusselt film on a
// slipping bed (tests/validation/test_film.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "boundaries/wall_shear/wall_shear.h"

namespace breach {
namespace {

double spalding_yplus_exact(double up) {
  const double k = 0.41, b = 5.2, x = k * up;
  return up + std::exp(-k * b) * (std::exp(x) - 1 - x - x * x / 2 - x * x * x / 6);
}

// The inverse recovers u+ from Re_y = u+ y+(u+) over u+ = 0.001 .. 50 (Re_y 1e-6 .. 4e10).
TEST(WallShear, SpaldingInverseRecoversUplus) {
  double worst = 0;
  for (int k = 0; k <= 400; ++k) {
    const double up = 1e-3 * std::pow(5e4, k / 400.0);
    const double re = up * spalding_yplus_exact(up);
    const double got = spalding_uplus(real(re));
    worst = std::max(worst, std::abs(got / up - 1));
  }
  std::printf("Spalding inverse: worst relative error in u+ %.2e\n", worst);
  EXPECT_LT(worst, 2e-5);
}

// Deep in the sublayer the wall stress is the laminar one, nu U / y (y+ = u+ to 1e-5 at u+ = 0.1).
TEST(WallShear, SublayerIsLaminarStress) {
  const real U = real(0.002), y = real(5e-4), nu = real(1e-3);  // the Nusselt film's first layer: Re_y = 1e-3
  const double laminar = double(nu) * double(U) / double(y);
  EXPECT_NEAR(wall_shear_utau2(U, y, nu) / laminar, 1.0, 1e-4);
}

// In the log layer (y+ = 1e3 to 1e5) Spalding's formula is the log law: u+ = ln(y+)/kappa + B
// to 0.1 %; at 1 m scale (U = 3 m/s, y = 1 cm, water) u_tau = 0.132 m/s, y+ = 1320, u+ = 22.7.
TEST(WallShear, LogLayerIsLogLaw) {
  for (double yplus : {1e3, 1e4, 1e5}) {
    const double up = std::log(yplus) / 0.41 + 5.2;
    const double re = up * yplus;
    EXPECT_NEAR(spalding_uplus(real(re)) / up, 1.0, 1e-3) << "y+ = " << yplus;
  }
  const real ut2 = wall_shear_utau2(real(3), real(0.01), real(1e-6));
  const double ut = std::sqrt(double(ut2));
  EXPECT_NEAR(3.0 / ut, std::log(0.01 * ut / 1e-6) / 0.41 + 5.2, 0.05);
  EXPECT_NEAR(ut, 0.132, 0.001);
}

TEST(WallShear, NoVelocityNoStress) {
  EXPECT_EQ(wall_shear_utau2(real(0), real(0.01), real(1e-6)), real(0));
}

// Only the first layer of wall particles stands for the surface (depth |g| / 2 below dp).
TEST(WallShear, PatchesAreTheFirstLayer) {
  const real dp = real(0.01);
  EXPECT_TRUE(is_shear_patch(Real4{0, 0, dp, 0}, dp));            // depth dp / 2
  EXPECT_FALSE(is_shear_patch(Real4{0, 0, real(3) * dp, 0}, dp));  // depth 1.5 dp: second layer
  EXPECT_FALSE(is_shear_patch(Real4{0, 0, 0, 0}, dp));             // no wetted surface
}

}  // namespace
}  // namespace breach
