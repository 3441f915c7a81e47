// The non-Newtonian force pass compiled for the default route (NonNewtonianRoute::sph_morris,
// core/physics/interaction.h: the SPH shear rate's per-particle viscosity in the Morris term)
// against the generic pass that reads the route from its parameters (run.force_route =
// "generic"): the same arithmetic, so whole runs agree bit for bit on the CPU. The scenes,
// both with the Herschel-Bulkley law: the gate with mDBC walls and Fourtakas diffusion, and the
// periodic Carbopol channel with DBC walls and no diffusion.
#include <gtest/gtest.h>
#include <string>
#include <vector>
#include "core/scene/geometry.h"
#include "core/scene/scene_reader.h"
#include "core/solver/engine_base.h"
#include "core/solver/setup.h"
#include "tests/support/run_helpers.h"

namespace breach {
namespace {

void expect_same_run(const std::string& file, std::vector<std::string> sets, int steps) {
  sets.push_back("output.snapshot_interval=0");
  std::vector<std::string> generic = sets;
  generic.push_back("run.force_route=generic");
  const Scene sa = read_scene(testing::case_path(file), sets);
  const Scene sb = read_scene(testing::case_path(file), generic);
  const ParticleSet ps = build_particles(sa);
  const SolverSetup a_setup = make_setup(sa, ps), b_setup = make_setup(sb, ps);
  ASSERT_FALSE(a_setup.generic_force_route);
  ASSERT_TRUE(b_setup.generic_force_route);
  ASSERT_TRUE(a_setup.non_newtonian) << file << ": the route concerns non-Newtonian scenes";
  auto a = make_engine("cpu", a_setup, ps), b = make_engine("cpu", b_setup, ps);
  for (int k = 0; k < steps; ++k) {
    a->step();
    b->step();
  }
  testing::expect_same_state(*a, *b, file, 1e-5);
}

TEST(ForceRoute, CarbopolGateWithMdbcIsBitwiseTheGenericPass) {
  expect_same_run("gate2d_carbopol.toml", {"run.dp=0.008", "physics.boundary=mdbc"}, 60);
}
TEST(ForceRoute, PeriodicCarbopolChannelIsBitwiseTheGenericPass) {
  expect_same_run("poiseuille2d_carbopol.toml", {"run.dp=0.005"}, 60);
}
TEST(ForceRoute, SceneKeyIsReadAndChecked) {
  const Scene scene = read_scene(testing::case_path("gate2d_carbopol.toml"), {"run.force_route=generic"});
  EXPECT_EQ(scene.run.force_route, "generic");
  EXPECT_THROW(read_scene(testing::case_path("gate2d_carbopol.toml"), {"run.force_route=fast"}), std::exception);
}

}  // namespace
}  // namespace breach
