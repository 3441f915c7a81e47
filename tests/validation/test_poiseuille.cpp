// Plane Poiseuille flow of a Newtonian fluid between DBC walls (PHYSICS.md 12.1, n = 1):
// the steady profile against u(z) = g_x / (2 nu) (b^2 - z^2) with the walls' surfaces at
// z = +-b. DBC is reported, not held to the 1 % of issue 3: its no-slip lies behind the
// wall surface (the "partly slipping" DBC wall of issue 6), so the channel flows as a wider
// one. mDBC and ghost walls (issue 6) are to meet 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/run_helpers.h"

namespace breach {
namespace {

TEST(Poiseuille, NewtonianWithDbcWallsReported) {
  const Scene scene = read_scene(testing::case_path("poiseuille2d_newtonian.toml"), {"output.snapshot_interval=0"});
  RunOptions opt;
  opt.out_dir = testing::temp_dir("run");
  opt.backend = "cpu";
  opt.quiet = true;
  double l2 = 0, umax_sim = 0, umax_exact = 0;
  const RunResult r = run_scene(scene, opt, testing::probes_and([&](EngineBase& e, const SolverSetup& s) {
    if (e.time() < s.t_end - 1e-9) return;
    const HostSnapshot snap = e.snapshot();
    const double b = 0.05, g = s.gravity[0], nu = s.nu;
    double sum2 = 0;
    std::size_t n = 0;
    umax_exact = g / (2 * nu) * b * b;
    for (std::size_t i = 0; i < snap.size(); ++i) {
      if (snap.code[i] != kFluid) continue;
      const double z = snap.position[i].z, u = snap.velocity_density[i].x;
      const double exact = g / (2 * nu) * (b * b - z * z);
      sum2 += (u - exact) * (u - exact);
      umax_sim = std::max(umax_sim, u);
      ++n;
    }
    l2 = std::sqrt(sum2 / double(n)) / umax_exact;
  }));
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_EQ(r.particles_out, 0);
  std::printf("Poiseuille (Newtonian, DBC, dp = b/20): L2 error %.4f of the centreline speed; centreline %.4f m/s "
              "vs exact %.4f m/s\n",
              l2, umax_sim, umax_exact);
  // Measured 7.3 % (README.md); the bound catches a regression, it is not the target.
  EXPECT_LT(l2, 0.10);
  EXPECT_GT(umax_sim, umax_exact);  // DBC slips: the flow is faster than the no-slip solution
}

}  // namespace
}  // namespace breach
