// The per-step neighbour list (core/neighbours/neighbour_list.h) must give the same pairs in
// the same order as the cell-grid query: with one force pass per step (Verlet) the states
// agree bitwise, for the artificial, laminar+SPS and non-Newtonian passes, across periodic
// axes, and when particles overflow the list's capacity and fall back to the cell grid.
// With Symplectic the second pass runs at predicted positions, where the cell query visits
// the cells of the moved particle: same pairs, summation order may differ in the last bits.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/scene/geometry.h"
#include "core/scene/scene_reader.h"
#include "core/solver/engine_base.h"
#include "core/solver/setup.h"
#include "tests/support/run_helpers.h"

namespace breach {
namespace {

struct Pair {
  EngineState with_list, without;
};

// Runs `steps` steps of a case with and without the list, on the same grid (skin 0.05).
Pair run_both(const std::string& file, std::vector<std::string> sets, int steps, std::uint32_t capacity = 0) {
  sets.push_back("output.snapshot_interval=0");
  const Scene scene = read_scene(testing::case_path(file), sets);
  const ParticleSet ps = build_particles(scene);
  SolverSetup on = make_setup(scene, ps), off = on;
  on.neighbour_list = NeighbourListMode::on;
  on.list_steps = 1;  // a list per step: the cell query's order, so bitwise its results
  on.list_capacity = capacity;
  off.neighbour_list = NeighbourListMode::off;
  off.grid_skin = 0.05;
  auto a = make_engine("cpu", on, ps), b = make_engine("cpu", off, ps);
  for (int k = 0; k < steps; ++k) {
    a->step();
    b->step();
  }
  return Pair{a->save_state(), b->save_state()};
}

void expect_bitwise(const Pair& p) {
  ASSERT_EQ(p.with_list.position.size(), p.without.position.size());
  ASSERT_EQ(p.with_list.id, p.without.id);
  std::size_t differ = 0;
  double max_dv = 0;
  for (std::size_t k = 0; k < p.without.position.size(); ++k) {
    const Real4 a = p.with_list.velocity_density[k], b = p.without.velocity_density[k];
    const Real4 x = p.with_list.position[k], y = p.without.position[k];
    if (a.x != b.x || a.y != b.y || a.z != b.z || a.w != b.w || x.x != y.x || x.y != y.y || x.z != y.z) ++differ;
    max_dv = std::max(max_dv, double(std::fabs(a.x - b.x) + std::fabs(a.z - b.z)));
  }
  EXPECT_EQ(differ, 0u) << "particles whose state differs; max |dv| = " << max_dv << " m/s";
  EXPECT_EQ(p.with_list.time, p.without.time);
}

TEST(NeighbourList, DamBreakVerletIsBitwiseTheCellQuery) {
  expect_bitwise(run_both("dambreak3d_dsph.toml", {"run.dp=0.03", "physics.integrator=verlet"}, 40));
}

TEST(NeighbourList, OverflowFallsBackToTheCellQuery) {
  // A bulk particle has about 200 candidates within 2h (1.05): with room for 128 most of the
  // bulk overflows and uses the cell grid, particles near the surface and walls the list.
  expect_bitwise(run_both("dambreak3d_dsph.toml", {"run.dp=0.03", "physics.integrator=verlet"}, 40, 128));
}

TEST(NeighbourList, SpsAndDensityDiffusionAreBitwiseTheCellQuery) {
  expect_bitwise(run_both("dambreak3d_dsph.toml",
                          {"run.dp=0.03", "physics.integrator=verlet", "physics.viscosity=laminar+sps",
                           "physics.density_diffusion=fourtakas"},
                          40));
}

TEST(NeighbourList, PeriodicCarbopolChannelIsBitwiseTheCellQuery) {
  // Periodic x, the strain-rate pass and the wall-velocity mirror, with SPH and FDA rates.
  for (const char* rate : {"physics.shear_rate=sph", "physics.shear_rate=fda"})
    expect_bitwise(run_both("poiseuille2d_carbopol.toml", {"run.dp=0.005", "physics.integrator=verlet", rate}, 60));
}

TEST(NeighbourList, CarbopolChannelWithMdbcIsBitwiseTheCellQuery) {
  // mDBC walls get their own rate from wall and fluid neighbours: the list then holds the
  // boundary-boundary pairs of wall particles too.
  expect_bitwise(run_both("poiseuille2d_carbopol.toml",
                          {"run.dp=0.005", "physics.integrator=verlet", "physics.boundary=mdbc"}, 60));
}

TEST(NeighbourList, SymplecticAgreesWithTheCellQuery) {
  const Pair p = run_both("dambreak3d_dsph.toml", {"run.dp=0.03"}, 40);
  ASSERT_EQ(p.with_list.id, p.without.id);
  double max_dv = 0, vmax = 0;
  for (std::size_t k = 0; k < p.without.velocity_density.size(); ++k) {
    const Real4 a = p.with_list.velocity_density[k], b = p.without.velocity_density[k];
    max_dv = std::max(max_dv, double(std::fabs(a.x - b.x) + std::fabs(a.y - b.y) + std::fabs(a.z - b.z)));
    vmax = std::max(vmax, double(std::fabs(b.x) + std::fabs(b.y) + std::fabs(b.z)));
  }
  EXPECT_GT(vmax, 0.05);  // the column has started to fall
  EXPECT_LE(max_dv, 1e-4 * vmax);
}

// One list serving several steps (run.neighbour_list_steps; neighbour_list.h): between builds
// the particles are neither re-sorted nor re-listed, and the drift check rebuilds before any
// particle could have moved the skin's half-width. The invariant is that the list holds every
// pair within 2h at every step; the engine's brute-force count checks it after each step of a
// 2D dam break in full flow (fronts at several m/s), and the same run without the drift check
// shows that the count does see missing pairs.
struct ReuseRun {
  std::int64_t missing = 0, steps = 0, builds = 0;
};
ReuseRun run_reused(bool drift_check, long list_steps, const char* boundary = "dbc") {
  const Scene scene = read_scene(testing::case_path("dambreak2d_koshizuka.toml"),
                                 {"run.dp=0.04", "output.snapshot_interval=0", std::string("physics.boundary=") + boundary});
  const ParticleSet ps = build_particles(scene);
  SolverSetup s = make_setup(scene, ps);
  s.neighbour_list = NeighbourListMode::on;
  s.list_steps = list_steps;
  s.list_drift_check = drift_check;
  auto e = make_engine("cpu", s, ps);
  while (e->time() < 0.25) e->step();  // the collapse under way: the front near x = 2 m
  ReuseRun r;
  const std::int64_t b0 = e->list_builds();
  for (int k = 0; k < 200; ++k) {
    e->step();
    r.missing += e->list_missing_pairs();
  }
  r.steps = 200;
  r.builds = e->list_builds() - b0;
  return r;
}

TEST(NeighbourListReuse, TheDriftCheckKeepsEveryPairListed) {
  const ReuseRun r = run_reused(true, 50);
  EXPECT_EQ(r.missing, 0);
  EXPECT_LT(r.builds, r.steps);      // lists were reused
  EXPECT_GT(r.builds, r.steps / 50);  // and the drift check, not only the age, rebuilt them
}

// mDBC walls list the fluid around their ghost nodes (node lists), checked there.
TEST(NeighbourListReuse, TheDriftCheckKeepsEveryNodePairListed) {
  const ReuseRun r = run_reused(true, 50, "mdbc");
  EXPECT_EQ(r.missing, 0);
  EXPECT_LT(r.builds, r.steps);
  EXPECT_GT(r.builds, r.steps / 50);
}

TEST(NeighbourListReuse, WithoutTheDriftCheckPairsAreMissed) {
  const ReuseRun r = run_reused(false, 50);
  EXPECT_EQ(r.builds, r.steps / 50);
  EXPECT_GT(r.missing, 0);
}

// The same pairs as the per-step cell query, summed in the order of the list's build: a 3D
// dam break (Symplectic, 60 steps) agrees to rounding with lists serving up to 10 steps, and
// so do the mDBC walls of the 2D water gate (the module's pass queries the unsorted grid from
// the ghost nodes through node lists; the wall-contact clamp and the rising gate move
// particles between builds).
void expect_reuse_agrees(const std::string& file, std::vector<std::string> sets, int steps, double rel) {
  sets.push_back("output.snapshot_interval=0");
  const Scene scene = read_scene(testing::case_path(file), sets);
  const ParticleSet ps = build_particles(scene);
  SolverSetup on = make_setup(scene, ps), off = on;
  on.neighbour_list = NeighbourListMode::on;
  on.list_steps = 10;
  off.neighbour_list = NeighbourListMode::off;
  auto a = make_engine("cpu", on, ps), b = make_engine("cpu", off, ps);
  for (int k = 0; k < steps; ++k) {
    a->step();
    b->step();
  }
  EXPECT_LT(a->list_builds(), steps / 2);
  EXPECT_EQ(a->list_missing_pairs(), 0);
  const EngineState x = a->save_state(), y = b->save_state();
  // Particle order differs (the reused run sorted last at its latest build): match by id.
  std::vector<std::size_t> at(y.id.size());
  for (std::size_t k = 0; k < y.id.size(); ++k) at[y.id[k]] = k;
  double max_dv = 0, vmax = 0, max_dx = 0;
  for (std::size_t k = 0; k < x.id.size(); ++k) {
    const std::size_t m = at[x.id[k]];
    const Real4 va = x.velocity_density[k], vb = y.velocity_density[m];
    const Real4 pa = x.position[k], pb = y.position[m];
    max_dv = std::max(max_dv, double(std::fabs(va.x - vb.x) + std::fabs(va.y - vb.y) + std::fabs(va.z - vb.z)));
    max_dx = std::max(max_dx, double(std::fabs(pa.x - pb.x) + std::fabs(pa.y - pb.y) + std::fabs(pa.z - pb.z)));
    vmax = std::max(vmax, double(std::fabs(vb.x) + std::fabs(vb.y) + std::fabs(vb.z)));
  }
  EXPECT_GT(vmax, 0.05);
  EXPECT_LE(max_dv, rel * vmax) << "max |dv| " << max_dv << " m/s, max |dx| " << max_dx << " m";
}

TEST(NeighbourListReuse, DamBreakAgreesWithTheCellQuery) {
  expect_reuse_agrees("dambreak3d_dsph.toml", {"run.dp=0.03"}, 60, 1e-4);
}

TEST(NeighbourListReuse, MdbcGateAgreesWithTheCellQuery) {
  expect_reuse_agrees("gate2d_water.toml", {"run.dp=0.01", "physics.boundary=mdbc"}, 200, 1e-3);
}

// Ghost walls: the module's pass returns early for a node whose list holds no fluid
// (list_holds_no_fluid); the cell query walks every node.
TEST(NeighbourListReuse, GhostGateAgreesWithTheCellQuery) {
  expect_reuse_agrees("gate2d_water.toml", {"run.dp=0.01", "physics.boundary=ghost"}, 200, 1e-3);
}

// A non-Newtonian fluid behind mDBC walls: the walls list around themselves (the strain-rate
// pass walks from them), the module's pass walks the cell grid from the nodes and returns
// early where passes::NodeSeesFluid found no fluid; a dry wall's rate is 0 (StrainRatePass).
TEST(NeighbourListReuse, CarbopolMdbcGateAgreesWithTheCellQuery) {
  expect_reuse_agrees("gate2d_carbopol.toml", {"run.dp=0.01", "physics.boundary=mdbc"}, 200, 1e-3);
}
// The same with the walls' second list, around their ghost nodes (run.node_lists = "on"):
// list_missing_pairs checks that list too.
TEST(NeighbourListReuse, CarbopolMdbcGateWithNodeListsAgreesWithTheCellQuery) {
  expect_reuse_agrees("gate2d_carbopol.toml", {"run.dp=0.01", "physics.boundary=mdbc", "run.node_lists=on"}, 200,
                      1e-3);
}

// The walls' second list (run.node_lists = "on") holds the candidates that the module's
// pass meets walking the cell grid from the node ("off"), in the same order: whole runs with
// the list on agree bit for bit, behind mDBC walls (fixed and the rising gate, whose nodes
// move between builds) and ghost walls, and the second list costs its capacity in memory.
TEST(NodeLists, SecondListIsBitwiseTheCellWalkFromTheNode) {
  for (const char* boundary : {"mdbc", "ghost"}) {
    std::vector<std::string> sets = {"run.dp=0.01", "output.snapshot_interval=0", "run.neighbour_list=on",
                                     std::string("physics.boundary=") + boundary};
    std::vector<std::string> on = sets, off = sets;
    on.push_back("run.node_lists=on");
    off.push_back("run.node_lists=off");
    const Scene sa = read_scene(testing::case_path("gate2d_carbopol.toml"), on);
    const Scene sb = read_scene(testing::case_path("gate2d_carbopol.toml"), off);
    const ParticleSet ps = build_particles(sa);
    const SolverSetup a_setup = make_setup(sa, ps), b_setup = make_setup(sb, ps);
    ASSERT_TRUE(a_setup.separate_node_lists);
    ASSERT_FALSE(b_setup.separate_node_lists);
    auto a = make_engine("cpu", a_setup, ps), b = make_engine("cpu", b_setup, ps);
    EXPECT_EQ(a->bytes_per_particle(), b->bytes_per_particle() + 4 * neighbour_list_capacity(a_setup)) << boundary;
    for (int k = 0; k < 150; ++k) {
      a->step();
      b->step();
    }
    EXPECT_LT(a->list_builds(), 75) << boundary;
    EXPECT_EQ(a->list_missing_pairs(), 0) << boundary;
    testing::expect_same_state(*a, *b, boundary, 1e-3);
  }
}

// run.step_overlap = "on" (Engine::step): a Symplectic step queues the next step's first force
// pass before it reads its limits, and the next step uses it when the list still serves. The
// pass is the one the next step would run (same list, same positions, same time), so whole
// runs agree bit for bit with "off": water behind DBC walls, the Carbopol gate behind mDBC
// walls (its rising gate moves the nodes between builds), water behind ghost walls; with a
// snapshot taken between steps (it runs the module's pass again) on the overlapped run only.
// Some steps must have been overlapped, and some of those passes redone after a sort.
TEST(StepOverlap, RunsAreBitwiseTheStepWithoutOverlap) {
  const std::vector<std::pair<const char*, std::vector<std::string>>> cases = {
      {"gate2d_water.toml", {}},
      {"gate2d_carbopol.toml", {"physics.boundary=mdbc"}},
      {"gate2d_water.toml", {"physics.boundary=ghost"}}};
  for (const auto& [file, extra] : cases) {
    std::vector<std::string> sets = {"run.dp=0.01", "output.snapshot_interval=0", "run.neighbour_list=on",
                                     "physics.integrator=symplectic"};
    for (const auto& x : extra) sets.push_back(x);
    std::vector<std::string> on = sets, off = sets;
    on.push_back("run.step_overlap=on");
    off.push_back("run.step_overlap=off");
    const Scene sa = read_scene(testing::case_path(file), on), sb = read_scene(testing::case_path(file), off);
    const ParticleSet ps = build_particles(sa);
    const SolverSetup a_setup = make_setup(sa, ps), b_setup = make_setup(sb, ps);
    ASSERT_TRUE(a_setup.step_overlap);
    ASSERT_FALSE(b_setup.step_overlap);
    auto a = make_engine("cpu", a_setup, ps), b = make_engine("cpu", b_setup, ps);
    for (int k = 0; k < 200; ++k) {
      a->step();
      b->step();
      if (k % 25 == 7) (void)a->snapshot();
    }
    const std::string what = std::string(file) + (extra.empty() ? "" : " " + extra[0]);
    EXPECT_GT(a->overlapped_steps(), 100) << what;
    EXPECT_LT(a->overlap_misses(), a->overlapped_steps()) << what;
    EXPECT_EQ(b->overlapped_steps(), 0) << what;
    EXPECT_EQ(a->list_builds(), b->list_builds()) << what;
    std::printf("%s: %lld of 200 steps overlapped, %lld of those passes redone, %lld list builds\n", what.c_str(),
                static_cast<long long>(a->overlapped_steps()), static_cast<long long>(a->overlap_misses()),
                static_cast<long long>(a->list_builds()));
    testing::expect_same_state(*a, *b, what, 1e-3);
  }
}

// run.step_overlap = "auto" stops queueing once more than one queued pass in 32 was redone
// (Engine::overlap_pays). The list's forecast (the drift at the last read plus two steps of
// the last step's reach) cannot see a body's imposed velocity jump: the 2D water gate's
// plate, moved at 3 m/s and stopped every other 0.3 ms, voids a fifth of the passes "on"
// queues (127 queued, 30 redone in 250 steps at dp = 10 mm). Until session 31 the wall-contact
// clamp's kicks at the 3D gate's lower edge did the same (50 of 221 behind mDBC walls); with
// the clamp measuring the faces there (boundaries/contact/clamp.h) they redo 3 of 225. The
// run stays bit for bit the run without.
TEST(StepOverlap, AutoStopsWhereQueuedPassesAreRedone) {
  std::vector<std::string> sets = {"run.dp=0.01", "output.snapshot_interval=0", "run.neighbour_list=on",
                                   "physics.integrator=symplectic"};
  for (int k = 0; k < 200; ++k) {
    const std::string m = "body.0.motion." + std::to_string(k) + ".";
    sets.push_back(m + "start=" + std::to_string(k * 0.0003));
    sets.push_back(m + "stop=" + std::to_string((k + 1) * 0.0003));
    sets.push_back(m + (k % 2 == 0 ? "velocity=[0,0,3.0]" : "velocity=[0,0,0.0]"));
  }
  auto engine_with = [&](const char* mode) {
    std::vector<std::string> v = sets;
    v.push_back(std::string("run.step_overlap=") + mode);
    const Scene sc = read_scene(testing::case_path("gate2d_water.toml"), v);
    const ParticleSet ps = build_particles(sc);
    return make_engine("cpu", make_setup(sc, ps), ps);
  };
  auto on = engine_with("on"), automatic = engine_with("auto"), off = engine_with("off");
  for (int k = 0; k < 250; ++k) {
    on->step();
    automatic->step();
    off->step();
  }
  std::printf("on: %lld queued, %lld redone; auto: %lld queued, %lld redone\n",
              static_cast<long long>(on->overlapped_steps()), static_cast<long long>(on->overlap_misses()),
              static_cast<long long>(automatic->overlapped_steps()), static_cast<long long>(automatic->overlap_misses()));
  // The case is one where queueing does not pay: "on" redoes more than one pass in 32.
  ASSERT_GT(32 * on->overlap_misses(), on->overlapped_steps());
  ASSERT_GE(automatic->overlapped_steps(), 32);  // auto queued at first
  // auto passed the bound and queued nothing after: its count is where the bound was passed.
  EXPECT_GT(32 * automatic->overlap_misses(), automatic->overlapped_steps());
  EXPECT_LT(automatic->overlapped_steps(), on->overlapped_steps());
  EXPECT_EQ(off->overlapped_steps(), 0);
  testing::expect_same_state(*automatic, *off, "auto against off", 1e-3);
  testing::expect_same_state(*on, *off, "on against off", 1e-3);
}

// SolverSetup::fused_passes: the kernels that write densities (the Symplectic predictor and
// corrector, the mDBC and ghost passes) write their EOS pressures too, so a force pass runs
// PressurePass only after a sort, a Verlet step or a restore; and without a wall-contact clamp
// the corrector's kernel takes the list's drift maxima. The pressures and maxima are the same
// numbers, so whole runs agree bit for bit with the separate passes, and rebuild their lists
// at the same steps: water behind DBC walls (with the step overlap), the Carbopol gate behind
// mDBC walls (also with the corrector reusing the predictor's wall values, and without the
// clamp), water behind ghost walls, and Verlet; with snapshots on the fused run (the module's
// pass again) and a checkpoint restored.
TEST(FusedPasses, RunsAreBitwiseTheSeparatePasses) {
  const std::vector<std::pair<const char*, std::vector<std::string>>> cases = {
      {"gate2d_water.toml", {"physics.integrator=symplectic", "run.step_overlap=on"}},
      // A thin skin: the drift check, not the list's age, decides most rebuilds.
      {"dambreak2d_koshizuka.toml", {"run.dp=0.04", "physics.integrator=symplectic", "run.neighbour_list_skin=0.02"}},
      {"gate2d_carbopol.toml", {"physics.boundary=mdbc", "physics.integrator=symplectic"}},
      {"gate2d_carbopol.toml",
       {"physics.boundary=mdbc", "physics.integrator=symplectic", "physics.boundary_update=predictor"}},
      {"gate2d_carbopol.toml", {"physics.boundary=mdbc", "physics.integrator=symplectic", "physics.wall_contact=none"}},
      {"gate2d_water.toml", {"physics.boundary=ghost", "physics.integrator=symplectic"}},
      {"gate2d_water.toml", {"physics.boundary=mdbc", "physics.integrator=verlet"}}};
  for (const auto& [file, extra] : cases) {
    std::vector<std::string> sets = {"run.dp=0.01", "output.snapshot_interval=0", "run.neighbour_list=on"};
    for (const auto& x : extra) sets.push_back(x);
    const Scene scene = read_scene(testing::case_path(file), sets);
    const ParticleSet ps = build_particles(scene);
    SolverSetup fused = make_setup(scene, ps), plain = fused;
    ASSERT_TRUE(fused.fused_passes);
    plain.fused_passes = false;
    auto a = make_engine("cpu", fused, ps), b = make_engine("cpu", plain, ps);
    std::string what = file;
    for (const auto& x : extra) what += " " + x;
    for (int k = 0; k < 400; ++k) {
      a->step();
      b->step();
      if (k % 25 == 7) (void)a->snapshot();
      if (k == 240) {  // both: a restore sorts, and the sort order decides the sums' order
        a->restore_state(a->save_state());
        b->restore_state(b->save_state());
      }
    }
    EXPECT_GT(a->list_builds(), 1) << what;
    EXPECT_LT(a->list_builds(), 380) << what;
    EXPECT_EQ(a->list_builds(), b->list_builds()) << what;
    std::printf("%s: %lld list builds in 400 steps\n", what.c_str(), static_cast<long long>(a->list_builds()));
    testing::expect_same_state(*a, *b, what, 1e-3);
  }
}

// run.neighbour_list = "auto": a backend whose flag is set (CUDA) lists the neighbours for
// every scene, one whose flag is clear (the CPU) for none; "on" and "off" override it.
TEST(NeighbourList, AutoFollowsTheBackendsFlag) {
  auto setup = [](const char* file, std::vector<std::string> sets) {
    sets.push_back("run.dp=0.03");
    const Scene scene = read_scene(testing::case_path(file), sets);
    return make_setup(scene, build_particles(scene));
  };
  const SolverSetup gel = setup("gate3d_carbopol.toml", {});
  const SolverSetup water = setup("gate3d_water.toml", {"physics.viscosity=laminar"});
  EXPECT_EQ(gel.list_steps, 10);  // run.neighbour_list_steps' default
  for (const SolverSetup* s : {&gel, &water}) {
    EXPECT_TRUE(uses_neighbour_list(*s, true));
    EXPECT_FALSE(uses_neighbour_list(*s, false));
  }
  EXPECT_FALSE(uses_neighbour_list(setup("gate3d_carbopol.toml", {"run.neighbour_list=off"}), true));
  EXPECT_TRUE(uses_neighbour_list(setup("gate3d_water.toml", {"run.neighbour_list=on"}), false));
  EXPECT_EQ(setup("gate3d_water.toml", {"run.neighbour_list_steps=1"}).list_steps, 1);
}

// The passes' lanes (Lanes, core/exec/hd.h): auto takes the most lanes, up to 4, that keep
// the walkers' threads within 4 x the device's resident threads; the CPU (0 resident) one.
TEST(ForceLanes, AutoKeepsTheThreadsWithinFourTimesTheDevice) {
  const std::int64_t h100 = 132 * 1024;          // 135,168 resident threads
  EXPECT_EQ(force_lanes(0, 58320, h100), 4);     // the DualSPHysics case at 107 k: its fluid
  EXPECT_EQ(force_lanes(0, 143748, h100), 2);    // the Carbopol gate at 300 k
  EXPECT_EQ(force_lanes(0, 760410, h100), 1);    // the DualSPHysics case at 1 M
  EXPECT_EQ(force_lanes(0, 3000, h100), 4);      // capped
  EXPECT_EQ(force_lanes(8, 760410, h100), 8);    // run.cuda_lanes wins on a GPU
  EXPECT_EQ(force_lanes(4, 58320, 0), 1);        // and the CPU always walks whole
  // The boundary module's pass (3 waves): wall particles of the DualSPHysics case at 107 k,
  // of the 300 k gates and of the DualSPHysics case at 1 M.
  EXPECT_EQ(force_lanes(0, 49610, h100, 3), 4);
  EXPECT_EQ(force_lanes(0, 160130, h100, 3), 2);
  EXPECT_EQ(force_lanes(0, 266716, h100, 3), 1);
}

}  // namespace
}  // namespace breach
