// A viscous film flowing down an incline (cases/film2d_inclined.toml): a no-slip bed below, a
// free surface above, the steady Nusselt profile u(z) = (g_x / nu) (H z - z^2 / 2) with zero
// shear stress at the surface z = H. It tests the viscous term next to a wall and at a
// truncated kernel support at once, which the channel flows (two walls) and the slump (no
// analytical profile) do not. Measured (t = 1.5 s, H = 20 dp; L2 of the fluid particles'
// u against the profile, in units of the surface speed 0.02 m/s; surface: the top layer's
// mean speed against the profile there; validation/results/film_free_surface.md):
//   DBC 7.19 % (surface +8.1 %), mDBC 0.87 % (+0.8 %), ghost 0.91 % (+0.5 %),
//   ghost with the normalised Morris term and the quadratic no-slip 2.07 % (-2.3 %).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/support/run_helpers.h"

namespace breach {
namespace {

struct FilmResult {
  double l2 = 0, surface_ratio = 0, top_z = 0;
};

FilmResult run_film(const std::vector<std::string>& extra) {
  FilmResult res;
  Scene scene;
  const RunResult r = testing::run_case_to_end("film2d_inclined.toml", extra, [&](const HostSnapshot& snap,
                                                                                const SolverSetup& s) {
    const double H = 0.02, g = s.gravity[0], nu = s.nu, us = g * H * H / (2 * nu);
    auto exact = [&](double z) { return g / nu * (H * z - z * z / 2); };
    double top = 0;
    for (std::size_t i = 0; i < snap.size(); ++i)
      if (snap.code[i] == kFluid) top = std::max(top, double(snap.position[i].z));
    double sum2 = 0, us_sim = 0, us_exact = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < snap.size(); ++i) {
      if (snap.code[i] != kFluid) continue;
      const double z = snap.position[i].z, u = snap.velocity_density[i].x;
      sum2 += (u - exact(z)) * (u - exact(z));
      ++n;
      if (z > top - 0.5 * s.dp) {
        us_sim += u;
        us_exact += exact(z);
      }
    }
    res.l2 = std::sqrt(sum2 / double(n)) / us;
    res.surface_ratio = us_sim / us_exact;
    res.top_z = top;
  }, &scene);
  EXPECT_TRUE(r.completed) << r.error;
  EXPECT_EQ(r.particles_out, 0);
  std::printf("Film (%s): L2 error %.4f of the surface speed; top layer at %.2f of its exact speed, z = %.5f m\n",
              scene.physics.boundary.c_str(), res.l2, res.surface_ratio, res.top_z);
  return res;
}

// Ghost walls (defaults): within 1.5 % (measured 0.91 %), surface within 2 %, and the film
// keeps its depth (top layer dp/2 below H = 0.02 m, to within a tenth of dp).
TEST(Film, InclinedFilmWithGhostWallsMatchesNusselt) {
  const FilmResult r = run_film({"physics.boundary=ghost"});
  EXPECT_LT(r.l2, 0.015);
  EXPECT_NEAR(r.surface_ratio, 1.0, 0.02);
  EXPECT_NEAR(r.top_z, 0.0195, 1e-4);
}

// DBC reported: its no-slip lies behind the wall surface, so the film runs fast (measured
// 7.2 %, surface +8 %); the bounds catch a regression and the sign.
TEST(Film, InclinedFilmWithDbcRunsFast) {
  const FilmResult r = run_film({"physics.boundary=dbc"});
  EXPECT_LT(r.l2, 0.10);
  EXPECT_GT(r.surface_ratio, 1.03);
}

// The wall-shear model (physics.wall_shear = "log-law", boundaries/wall_shear/wall_shear.h) on a
// bed that slips in the viscous terms (mDBC, mdbc_slip = "free-slip"): the law of the wall is
// then the bed's only friction. At the film's Re_y ~ 1e-3 it is the sublayer's tau_w = mu U / y,
// the stress of a linear profile from the wall to each particle, which is the parabola's to
// O(y / H): measured L2 3.3 %, surface +3.6 %. The bounds: 5 % and 6 %, against the 7.2 % and +8 %
// of DBC's no-slip. Without the model the same bed lets the film accelerate freely (g_x t =
// 0.15 m/s at 1.5 s, 7.5x the surface speed): the model carries the whole wall stress. (In the
// sublayer the film is not sensitive to the stress's size: the balance fixes the stress, and a
// stress law half as strong would only double the slip of the first row, +5 % at the surface.
// The size is checked exactly on a lattice in tests/boundaries/test_wall_shear.cpp.)
TEST(Film, WallShearModelHoldsTheFilmOnASlippingBed) {
  const FilmResult r = run_film({"physics.boundary=mdbc", "physics.mdbc_slip=free-slip", "physics.wall_shear=log-law"});
  EXPECT_LT(r.l2, 0.05);
  EXPECT_NEAR(r.surface_ratio, 1.0, 0.06);
  const FilmResult slip = run_film({"physics.boundary=mdbc", "physics.mdbc_slip=free-slip"});
  EXPECT_GT(slip.surface_ratio, 3.0);
}

}  // namespace
}  // namespace breach
