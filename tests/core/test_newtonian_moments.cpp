// physics.viscous_moments = "normalised" for a Newtonian fluid: the laminar Morris term divided
// by its kernel moment (core/physics/interaction.h). The setup takes it with a laminar term,
// names it among the active effects, allocates nothing for it, and refuses it with artificial
// viscosity (no Morris term to normalise) with an error naming the key. The physics (the
// Newtonian Poiseuille channel to 0.05 % with ghost walls) is tests/validation/test_poiseuille.cpp.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/scene/geometry.h"
#include "core/scene/scene_reader.h"
#include "core/solver/engine_base.h"
#include "core/solver/run.h"
#include "tests/support/run_helpers.h"

namespace breach {
namespace {

SolverSetup setup_of(std::vector<std::string> sets) {
  const Scene scene = read_scene(testing::case_path("poiseuille2d_newtonian.toml"), sets);
  return make_setup(scene, build_particles(scene));
}

bool has_effect(const SolverSetup& s, const std::string& name) {
  const auto e = s.active_effects();
  return std::find(e.begin(), e.end(), name) != e.end();
}

TEST(NewtonianMoments, LaminarTermIsNormalisedOnRequest) {
  const SolverSetup raw = setup_of({});
  const SolverSetup norm = setup_of({"physics.viscous_moments=normalised"});
  EXPECT_FALSE(raw.viscous_moments);
  EXPECT_TRUE(norm.viscous_moments);
  EXPECT_FALSE(norm.non_newtonian);
  EXPECT_FALSE(has_effect(raw, "viscous_moments:normalised"));
  EXPECT_TRUE(has_effect(norm, "viscous_moments:normalised"));
  const Scene scene = read_scene(testing::case_path("poiseuille2d_newtonian.toml"));
  const ParticleSet ps = build_particles(scene);
  EXPECT_EQ(make_engine("cpu", raw, ps)->bytes_per_particle(), make_engine("cpu", norm, ps)->bytes_per_particle());
}

TEST(NewtonianMoments, RefusedWithArtificialViscosity) {
  try {
    setup_of({"physics.viscous_moments=normalised", "physics.viscosity=artificial"});
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), "physics.viscous_moments");
    EXPECT_NE(std::string(e.what()).find("artificial viscosity has none"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace breach
