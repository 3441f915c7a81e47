// Hard cases that must stay stable, at resolutions only a GPU reaches in a test's time (label
// gpu). Koshizuka & Oka's dam break at dp = L/400 (332 k particles) behind mDBC walls whose
// inviscid terms see the no-slip velocity (mdbc_slip = "no-slip", the boundary comparison's
// mDBC-ns): with the scene's Verlet step and mDBC's default filter 0.1 the watchdog stopped it in
// tension at the bed at 0.54 s (session 37, validation/results/gpu-2026-12-25-s37/runs/
// mdbc_ns_dp400.log); with the Symplectic step it completes, with a front error of 9.0 % against
// the measured series (the CI test's bound is 10.2 %). About 30 s on an H200.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/scene/scene_reader.h"
#include "core/solver/engine_base.h"
#include "tests/support/run_helpers.h"
#include "validation/reference_series.h"

namespace breach {
namespace {

TEST(GpuStability, KoshizukaOkaNoSlipMdbcAtL400CompletesWithSymplectic) {
  if (!cuda_available()) GTEST_SKIP() << "no CUDA device";
  const Scene scene = read_scene(testing::case_path("dambreak2d_koshizuka.toml"),
                                 {"output.snapshot_interval=0", "run.dp=0.0025", "physics.boundary=mdbc",
                                  "physics.mdbc_slip=no-slip", "physics.integrator=symplectic"});
  RunOptions opt;
  opt.out_dir = testing::temp_dir("ko_mdbc_ns_l400");
  opt.backend = "cuda";
  opt.quiet = true;
  const RunResult r = run_scene(scene, opt, validation::scene_probes());
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_EQ(r.particles_out, 0);
  const auto measured = validation::read_series_csv(testing::source_dir() +
                                                    "/validation/data/KoshizukaOka1996_front_L1m_via_DualSPHysics.csv");
  const auto c = validation::compare(validation::read_series_csv(opt.out_dir + "/probes/front.csv"), measured);
  std::printf("Koshizuka-Oka front, mDBC no-slip, L/400, Symplectic, GPU: mean relative error %.4f, max %.4f over %d points\n",
              c.mean_relative_error, c.max_relative_error, c.n_points);
  EXPECT_EQ(c.n_points, int(measured.t.size()));
  EXPECT_LE(c.mean_relative_error, 0.102);
}

}  // namespace
}  // namespace breach
