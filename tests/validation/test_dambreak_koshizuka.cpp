// 2D dam break of Koshizuka & Oka (1996): the front position against the measured series
// (mean relative error over the measured times, the paper's metric), read from the CSV, and
// against the paper's own MPS computation of the same front.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/support/run_helpers.h"
#include "validation/reference_series.h"

namespace breach {
namespace {

// The scene uses DualSPHysics' own settings for this case. A third-party run of DualSPHysics
// 5.4.3's CaseDambreakVal2D (dp = 0.01 m) reported a mean relative error of 10.19 % against
// this series; Breach must do no worse. The 5 % target is NOT met with these
// settings (README.md, "Validation"): the measured front lags every SPH run early on, and
// neither a gate release nor another wall module closes that in a way that converges with dp
// (validation/results/cpu-2026-12-21/ko_release.md).
//
// The same run is also held to the front of Koshizuka & Oka's own MPS computation (an
// incompressible particle method, digitised by PySPH; validation/data/README.md), a
// code-to-code check that can fail where the measured series cannot tell: that computation
// runs 9-18 % ahead of the measured series after its first point (MRE 12 % over its 12 points
// in the series' range), and Breach's front lies within 1.8 % of it at every point (MRE 1.3 %,
// session 36, validation/results/cpu-2026-12-25-s36/ko_context.md, over its 17 points after the
// column at rest). The bound is 2 %: the same run with a gravity 5 % too weak (9.32 m/s^2,
// compared on the 9.81 clock; L1_dbc_g95 in that report) gives 3.1 % (max 4.2 %), and mDBC
// walls at this dp 2.4 %.
// One run of the scene (with the given --set overrides) and its front against the measured
// series and against the MPS computation.
struct KoFront {
  validation::Comparison measured;
  validation::Comparison mps;
};

KoFront run_and_compare(const std::vector<std::string>& sets) {
  std::vector<std::string> all{"output.snapshot_interval=0"};
  all.insert(all.end(), sets.begin(), sets.end());
  const Scene scene = read_scene(testing::case_path("dambreak2d_koshizuka.toml"), all);
  RunOptions opt;
  opt.out_dir = testing::temp_dir("run");
  opt.backend = "cpu";
  opt.quiet = true;
  const RunResult r = run_scene(scene, opt, validation::scene_probes());
  EXPECT_TRUE(r.completed) << r.error;
  EXPECT_EQ(r.particles_out, 0);

  KoFront out;
  const auto measured = validation::read_series_csv(testing::source_dir() +
                                                    "/validation/data/KoshizukaOka1996_front_L1m_via_DualSPHysics.csv");
  const auto simulated = validation::read_series_csv(opt.out_dir + "/probes/front.csv");
  out.measured = validation::compare(simulated, measured);
  std::printf("Koshizuka-Oka front (%s): mean relative error %.4f, max %.4f over %d points (dp %.3f m)\n",
              scene.physics.boundary.c_str(), out.measured.mean_relative_error,
              out.measured.max_relative_error, out.measured.n_points, scene.run.dp);

  // The MPS front in T = t sqrt(2 g / L), Z = x / L, on the laboratory's clock (g = 9.81 m/s^2,
  // which the scene must have) with the scene's L = 1 m column.
  auto mps = validation::read_series_csv(testing::source_dir() +
                                         "/validation/data/KoshizukaOka1996_MPS_front_dimensionless_via_PySPH.csv");
  const double L = 1.0;
  const double g = 9.81;
  EXPECT_EQ(scene.physics.gravity[2], -g);
  EXPECT_EQ(scene.fluids.at(0).shape.max[0] - scene.fluids.at(0).shape.min[0], L);
  for (double& t : mps.t) t *= std::sqrt(L / (2.0 * g));
  for (double& z : mps.v) z *= L;
  EXPECT_EQ(mps.t.front(), 0.0);  // the column at rest, as the report leaves it out
  mps.t.erase(mps.t.begin());
  mps.v.erase(mps.v.begin());
  out.mps = validation::compare(simulated, mps);
  std::printf("Koshizuka-Oka front (%s) against their MPS computation: mean relative error %.4f, max %.4f over %d points\n",
              scene.physics.boundary.c_str(), out.mps.mean_relative_error, out.mps.max_relative_error,
              out.mps.n_points);
  return out;
}

TEST(DamBreakKoshizukaOka, FrontNoWorseThanDualSPHysicsAndMatchesTheMPSComputation) {
  const KoFront f = run_and_compare({});
  EXPECT_EQ(f.measured.n_points, 15);
  EXPECT_LE(f.measured.mean_relative_error, 0.102) << "max relative error " << f.measured.max_relative_error;
  RecordProperty("mean_relative_error", std::to_string(f.measured.mean_relative_error));
  EXPECT_EQ(f.mps.n_points, 17);
  EXPECT_LE(f.mps.mean_relative_error, 0.02) << "max relative error " << f.mps.max_relative_error;
  RecordProperty("mean_relative_error_vs_mps", std::to_string(f.mps.mean_relative_error));
}

// The measured series of the boundary comparison (validation/boundaries.md, "The measured
// series"; validation/results/boundaries/ko_front.md) behind the other two modules, each with
// its defaults (the Verlet filter 0.1 among them), at the CI's dp: mDBC and ghost walls gave
// 7.91 % and 7.92 % (max 14.9 / 15.0 %) against the measured series, and 2.43 / 2.40 % (max 3.4 /
// 3.7 %) against the MPS front, which they trail: the artificial viscosity against the wall's own
// velocity slows them at this dp (without it, 10.4 % and 0.7 / 0.6 %), and less at finer dp
// (8.9-9.1 % and 1.5-1.7 % at L/400-L/800).
// The bounds: no worse than DualSPHysics' own case, and 3 % from the MPS computation. The second
// catches what the first rewards: mDBC with a gravity 5 % too weak (--set
// 'physics.gravity=[0,0,-9.3195]', compared on the 9.81 clock) gives 4.1 % (max 6.0 %) from the
// MPS front, and 5.9 % against the measured series (session 37, this project's CPU machine).
void expect_module_no_worse_and_near_the_mps(const std::string& boundary) {
  const KoFront f = run_and_compare({"physics.boundary=" + boundary});
  EXPECT_EQ(f.measured.n_points, 15);
  EXPECT_LE(f.measured.mean_relative_error, 0.102) << "max relative error " << f.measured.max_relative_error;
  EXPECT_EQ(f.mps.n_points, 17);
  EXPECT_LE(f.mps.mean_relative_error, 0.03) << "max relative error " << f.mps.max_relative_error;
}

TEST(DamBreakKoshizukaOka, MdbcWallsNoWorseThanDualSPHysicsAndNearTheMPSComputation) {
  expect_module_no_worse_and_near_the_mps("mdbc");
}

TEST(DamBreakKoshizukaOka, GhostWallsNoWorseThanDualSPHysicsAndNearTheMPSComputation) {
  expect_module_no_worse_and_near_the_mps("ghost");
}

}  // namespace
}  // namespace breach
