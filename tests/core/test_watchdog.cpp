// The watchdog stops a run with a diagnostic (which particle, where, when, probable cause)
// and writes the last good state and the failed one; the run reports completed = false.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/run_helpers.h"

namespace breach {
namespace {

namespace fs = std::filesystem;

RunResult run_koshizuka(const std::vector<std::string>& extra, const std::string& dir) {
  std::vector<std::string> sets = {"run.dp=0.05", "run.t_end=0.3", "output.snapshot_interval=0.1", "wall.0.layers=2"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  const Scene scene = read_scene(testing::case_path("dambreak2d_koshizuka.toml"), sets);
  RunOptions opt;
  opt.out_dir = dir;
  opt.backend = "cpu";
  opt.quiet = true;
  return run_scene(scene, opt, validation::scene_probes());
}

void expect_stopped(const RunResult& r, const std::string& dir, const std::string& phrase) {
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.error.find("watchdog"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find(phrase), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("t = "), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("probable cause"), std::string::npos) << r.error;
  EXPECT_TRUE(fs::exists(fs::path(dir) / "failed" / "snap_00000.h5"));
  EXPECT_TRUE(fs::exists(fs::path(dir) / "last_good" / "particles.xdmf"));
  std::ifstream f(fs::path(dir) / "summary.json");
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"completed\": false"), std::string::npos);
}

TEST(Watchdog, DensityOutOfBandNamesTheParticle) {
  const std::string dir = testing::temp_dir("band");
  const RunResult r = run_koshizuka({"run.density_band=0.002"}, dir);
  expect_stopped(r, dir, "density left the band");
  EXPECT_NE(r.error.find("particle id"), std::string::npos) << r.error;
}

TEST(Watchdog, ParticlesLeavingTheDomain) {
  // A domain ending at x = 1.5 m inside the 4 m tank: the front leaves it.
  const std::string dir = testing::temp_dir("out");
  const RunResult r = run_koshizuka({"domain.max=[1.5,0,3.1]", "wall.0.max=[1.4,0,3]", "wall.0.open_faces=[\"+z\",\"+x\"]",
                                     "run.max_out_fraction=0", "run.t_end=0.6"},
                                    dir);
  expect_stopped(r, dir, "left the domain");
}

TEST(Watchdog, TimeStepCollapse) {
  // dt_min above the CFL step: every step is clamped.
  const std::string dir = testing::temp_dir("dt");
  const RunResult r = run_koshizuka({"run.coef_dt_min=0.5", "run.dt_collapse_steps=5"}, dir);
  expect_stopped(r, dir, "time step collapsed");
}

TEST(Watchdog, ParticleStartingOutsideTheDomainIsASceneError) {
  // Three layers at dp = 0.05 m reach z = -0.125 m, below domain.min z = -0.1 m.
  EXPECT_THROW(run_koshizuka({"wall.0.layers=3"}, testing::temp_dir("start")), SceneError);
}

TEST(Watchdog, BlowUpFromAHugeFixedStep) {
  const std::string dir = testing::temp_dir("nan");
  const RunResult r = run_koshizuka({"run.dt_fixed=0.01"}, dir);
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.error.find("watchdog"), std::string::npos) << r.error;
  EXPECT_TRUE(fs::exists(fs::path(dir) / "failed" / "snap_00000.h5"));
}

}  // namespace
}  // namespace breach
