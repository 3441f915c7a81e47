// 2D dam break of Koshizuka & Oka (1996): the front position against the measured series
// (mean relative error over the measured times, the paper's metric), read from the CSV, and
// against the paper's own MPS computation of the same front.
#include <gtest/gtest.h>

#include <cmath>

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
TEST(DamBreakKoshizukaOka, FrontNoWorseThanDualSPHysicsAndMatchesTheMPSComputation) {
  const Scene scene = read_scene(testing::case_path("dambreak2d_koshizuka.toml"),
                                 {"output.snapshot_interval=0"});
  RunOptions opt;
  opt.out_dir = testing::temp_dir("run");
  opt.backend = "cpu";
  opt.quiet = true;
  const RunResult r = run_scene(scene, opt, validation::scene_probes());
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_EQ(r.particles_out, 0);

  const auto measured = validation::read_series_csv(testing::source_dir() +
                                                    "/validation/data/KoshizukaOka1996_front_L1m_via_DualSPHysics.csv");
  const auto simulated = validation::read_series_csv(opt.out_dir + "/probes/front.csv");
  const auto c = validation::compare(simulated, measured);
  EXPECT_EQ(c.n_points, 15);
  EXPECT_LE(c.mean_relative_error, 0.102) << "max relative error " << c.max_relative_error;
  RecordProperty("mean_relative_error", std::to_string(c.mean_relative_error));
  std::printf("Koshizuka-Oka front: mean relative error %.4f, max %.4f over %d points (dp %.3f m)\n",
              c.mean_relative_error, c.max_relative_error, c.n_points, scene.run.dp);

  // The MPS front in T = t sqrt(2 g / L), Z = x / L, on the laboratory's clock (g = 9.81 m/s^2,
  // which the scene must have) with the scene's L = 1 m column.
  auto mps = validation::read_series_csv(testing::source_dir() +
                                         "/validation/data/KoshizukaOka1996_MPS_front_dimensionless_via_PySPH.csv");
  const double L = 1.0;
  const double g = 9.81;
  ASSERT_EQ(scene.physics.gravity[2], -g);
  ASSERT_EQ(scene.fluids.at(0).shape.max[0] - scene.fluids.at(0).shape.min[0], L);
  for (double& t : mps.t) t *= std::sqrt(L / (2.0 * g));
  for (double& z : mps.v) z *= L;
  ASSERT_EQ(mps.t.front(), 0.0);  // the column at rest, as the report leaves it out
  mps.t.erase(mps.t.begin());
  mps.v.erase(mps.v.begin());
  const auto m = validation::compare(simulated, mps);
  EXPECT_EQ(m.n_points, 17);
  EXPECT_LE(m.mean_relative_error, 0.02) << "max relative error " << m.max_relative_error;
  RecordProperty("mean_relative_error_vs_mps", std::to_string(m.mean_relative_error));
  std::printf("Koshizuka-Oka front against their MPS computation: mean relative error %.4f, max %.4f over %d points\n",
              m.mean_relative_error, m.max_relative_error, m.n_points);
}

}  // namespace
}  // namespace breach
