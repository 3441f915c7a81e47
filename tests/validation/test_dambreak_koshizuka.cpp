// 2D dam break of Koshizuka & Oka (1996): the front position against the measured series
// (mean relative error over the measured times, the paper's metric), read from the CSV.
#include <gtest/gtest.h>

#include "tests/support/run_helpers.h"
#include "validation/reference_series.h"

namespace breach {
namespace {

TEST(DamBreakKoshizukaOka, FrontWithinFivePercentOfMeasured) {
  const Scene scene = read_scene(testing::case_path("dambreak2d_koshizuka.toml"),
                                 {"output.snapshot_interval=0"});
  RunOptions opt;
  opt.out_dir = testing::temp_dir("run");
  opt.backend = "cpu";
  opt.quiet = true;
  const RunResult r = run_scene(scene, opt, validation::scene_probes());
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_EQ(r.particles_out, 0);

  const auto measured = validation::read_series_csv(std::string(BREACH_SOURCE_DIR) +
                                                    "/validation/data/KoshizukaOka1996_front_L1m_via_DualSPHysics.csv");
  const auto simulated = validation::read_series_csv(opt.out_dir + "/probes/front.csv");
  const auto c = validation::compare(simulated, measured);
  EXPECT_EQ(c.n_points, 15);
  EXPECT_LE(c.mean_relative_error, 0.05) << "max relative error " << c.max_relative_error;
  RecordProperty("mean_relative_error", std::to_string(c.mean_relative_error));
  std::printf("Koshizuka-Oka front: mean relative error %.4f, max %.4f over %d points (dp %.3f m)\n",
              c.mean_relative_error, c.max_relative_error, c.n_points, scene.run.dp);
}

}  // namespace
}  // namespace breach
