// `breach check` reports the memory per particle without building the engine: its estimate
// (check_scene) must equal what the engine allocates, for every effect set that changes the
// fields; and a Newtonian scene must carry no rheology field (issue 3).
#include <gtest/gtest.h>

#include "core/scene/geometry.h"
#include "core/scene/scene_reader.h"
#include "core/solver/engine_base.h"
#include "core/solver/run.h"
#include "tests/support/run_helpers.h"

namespace breach {
namespace {

std::size_t engine_bytes(const Scene& scene) {
  const ParticleSet ps = build_particles(scene);
  return make_engine("cpu", make_setup(scene, ps), ps)->bytes_per_particle();
}

TEST(MemoryReport, CheckEstimateEqualsEngineAllocation) {
  const std::vector<std::pair<const char*, std::vector<std::string>>> cases = {
      {"gate3d_water.toml", {}},
      {"gate3d_water.toml", {"physics.integrator=verlet"}},
      {"gate3d_water.toml", {"physics.viscosity=laminar+sps"}},
      {"gate3d_carbopol.toml", {}},
      {"gate3d_carbopol.toml", {"physics.shear_rate=fda"}},
      {"gate3d_carbopol.toml", {"physics.viscous_form=constitutive"}},
      {"gate3d_carbopol.toml", {"run.neighbour_list=on"}},
      {"gate3d_water.toml", {"physics.boundary=mdbc"}},
      // the wall-shear model: the wall offsets (also behind DBC walls) and the patch sums
      {"gate3d_water.toml", {"physics.wall_shear=log-law"}},
      {"gate3d_water.toml", {"physics.wall_shear=log-law", "physics.boundary=mdbc"}},
      // Marrone ghosts: node offsets; with a viscous term also the no-slip velocity field
      {"gate3d_water.toml", {"physics.boundary=ghost"}},
      {"gate3d_water.toml", {"physics.boundary=ghost", "physics.viscosity=laminar"}},
      {"gate3d_carbopol.toml", {"physics.boundary=ghost"}},
      // walls that list around themselves: a second list around their nodes, or a flag per node
      {"gate3d_carbopol.toml", {"run.neighbour_list=on", "physics.boundary=mdbc"}},
      {"gate3d_carbopol.toml", {"run.neighbour_list=on", "physics.boundary=mdbc", "run.node_lists=on"}},
      {"gate3d_carbopol.toml", {"run.neighbour_list=on", "physics.boundary=ghost", "run.node_lists=on"}},
      // run.step_overlap behind walls with a pass: no copy of the walls' values (since session
      // 30), so these count what the cases without it count
      {"gate3d_water.toml", {"run.neighbour_list=on", "physics.boundary=mdbc", "run.step_overlap=on"}},
      {"gate3d_water.toml",
       {"run.neighbour_list=on", "physics.boundary=ghost", "physics.viscosity=laminar", "run.step_overlap=on"}},
  };
  for (const auto& [file, sets] : cases) {
    std::vector<std::string> s = sets;
    s.push_back("run.dp=0.03");
    const Scene scene = read_scene(testing::case_path(file), s);
    EXPECT_EQ(check_scene(scene).bytes_per_particle, engine_bytes(scene)) << file << " " << ::testing::PrintToString(sets);
  }
}

TEST(MemoryReport, GhostViscousVelocityFieldOnlyWithAViscousTerm) {
  // Ghosts add the node offsets (16 bytes, as mDBC) and, when a viscous term reads it, the
  // no-slip velocity field (16 more); with artificial viscosity no field.
  auto bytes = [](std::vector<std::string> sets) {
    sets.push_back("run.dp=0.03");
    return engine_bytes(read_scene(testing::case_path("gate3d_water.toml"), sets));
  };
  // mDBC's default no-slip-wall mode keeps the same no-slip field for its viscous terms;
  // the classic no-slip (one velocity for every term) needs none.
  EXPECT_EQ(bytes({"physics.boundary=ghost"}), bytes({"physics.boundary=mdbc"}));
  EXPECT_EQ(bytes({"physics.boundary=ghost", "physics.viscosity=laminar"}),
            bytes({"physics.boundary=mdbc", "physics.viscosity=laminar"}));
  EXPECT_EQ(bytes({"physics.boundary=ghost", "physics.viscosity=laminar"}),
            bytes({"physics.boundary=mdbc", "physics.mdbc_slip=no-slip", "physics.viscosity=laminar"}) + 16);
  EXPECT_EQ(bytes({"physics.boundary=ghost"}), bytes({"physics.boundary=mdbc", "physics.mdbc_slip=no-slip"}));
}

TEST(MemoryReport, NewtonianSceneHasNoRheologyFields) {
  // The same scene with the gel and with water: the gel adds exactly the viscosity and
  // shear-rate fields (4 + 4 bytes per particle, SPH route, Morris form), water none.
  const Scene water = read_scene(testing::case_path("gate3d_water.toml"), {"run.dp=0.03", "physics.viscosity=laminar"});
  const Scene gel = read_scene(testing::case_path("gate3d_carbopol.toml"), {"run.dp=0.03"});
  EXPECT_EQ(engine_bytes(gel), engine_bytes(water) + 8);
  EXPECT_EQ(engine_bytes(read_scene(testing::case_path("gate3d_carbopol.toml"),
                                    {"run.dp=0.03", "physics.viscous_form=constitutive"})),
            engine_bytes(water) + 8 + 24);
}

}  // namespace
}  // namespace breach
