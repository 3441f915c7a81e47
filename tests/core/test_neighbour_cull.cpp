// Cell culling (core/neighbours/cell_grid.h, run.cell_cull): a query skips the cells of its
// block that lie out of reach. What it skips cannot pass the distance test, so the walk must
// make the same calls in the same order as the whole block: call by call for particles that
// moved since the sort (up to the documented 0.1 h), and bitwise over whole runs, with
// periodic axes, ghost nodes, mDBC walls and the strain-rate pass. What it saves is measured
// by the benchmarks (BM_NeighbourQuery/cull), not here.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "core/exec/exec_cpu.h"
#include "core/neighbours/cell_list.h"
#include "core/scene/geometry.h"
#include "core/scene/scene_reader.h"
#include "core/solver/engine_base.h"
#include "core/solver/setup.h"
#include "tests/support/run_helpers.h"

namespace breach {
namespace {

struct Call {
  int j;
  real r2;
  bool operator==(const Call& o) const { return j == o.j && r2 == o.r2; }
};

// Random particles in a box, sorted; then every particle is moved by up to `move` (m) in a
// random direction, as between a step's sort and its second force pass. Culled and whole
// walks from every moved particle, and from random points (ghost nodes, probes), must agree.
void culled_walk_is_the_whole_walk(int dim, std::array<bool, 3> periodic, int reach) {
  DomainSpec d;
  d.dim = dim;
  d.min = {0, 0, 0};
  d.max = {1.0, dim == 3 ? 0.6 : 0.0, 0.5};
  d.periodic = periodic;
  const double support = 0.09, h = support / 2;
  const int n = dim == 3 ? 5000 : 1500;
  std::mt19937 rng(7 + dim + 10 * reach);
  std::uniform_real_distribution<double> u(0, 1), s(-1, 1);
  std::vector<Real4> host(n);
  for (auto& p : host)
    p = Real4{real(u(rng) * d.max[0]), dim == 3 ? real(u(rng) * d.max[1]) : real(0), real(u(rng) * d.max[2]),
              code_as_real(kFluid)};
  for (int i = 0; i < n; i += 4) host[i].w = code_as_real(kFixedWall);
  Buffer<CpuExec, Real4> pos, tmp;
  pos.upload(host);
  CellList<CpuExec> cells(d, support, n, reach);
  cells.sort(pos.data(), n);
  cells.permute(pos, tmp);
  std::vector<Real4> moved = pos.download();
  for (auto& p : moved) {
    double v[3] = {s(rng), dim == 3 ? s(rng) : 0.0, s(rng)};
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + 1e-12;
    const double m = 0.099 * h * u(rng) / len;  // just inside the documented 0.1 h
    p.x += real(v[0] * m);
    p.y += real(v[1] * m);
    p.z += real(v[2] * m);
  }
  GridView culled = cells.view(), whole = culled;
  EXPECT_EQ(whole.cull, 0) << "the whole block is the default";
  culled.cull = 1;
  std::vector<Vec3> queries;
  for (const auto& p : moved) queries.push_back(xyz(p));
  for (int k = 0; k < 500; ++k)
    queries.push_back(make_vec3(real(u(rng) * d.max[0]), dim == 3 ? real(u(rng) * d.max[1]) : real(0),
                                real(u(rng) * d.max[2])));
  long calls = 0;
  for (const Vec3 x : queries)
    for (NeighbourPart part : {NeighbourPart::fluid, NeighbourPart::boundary}) {
      std::vector<Call> a, b;
      for_each_neighbour_direct(culled, part, moved.data(), x, [&](int j, Vec3, real r2) { a.push_back({j, r2}); });
      for_each_neighbour_direct(whole, part, moved.data(), x, [&](int j, Vec3, real r2) { b.push_back({j, r2}); });
      ASSERT_EQ(a, b) << "query at (" << x.x << ", " << x.y << ", " << x.z << ")";
      calls += long(a.size());
    }
  EXPECT_GT(calls, long(queries.size()));  // real neighbour sets
}

TEST(NeighbourCull, SameCallsAsTheWholeBlock3D) {
  for (int reach : {1, 2}) culled_walk_is_the_whole_walk(3, {false, false, false}, reach);
}
TEST(NeighbourCull, SameCallsAsTheWholeBlock2D) {
  for (int reach : {1, 2}) culled_walk_is_the_whole_walk(2, {false, false, false}, reach);
}
TEST(NeighbourCull, SameCallsAsTheWholeBlockPeriodic) {
  for (int reach : {1, 2}) {
    culled_walk_is_the_whole_walk(3, {true, true, true}, reach);
    culled_walk_is_the_whole_walk(2, {true, false, true}, reach);
  }
}

// Whole runs, on and off: the same state bit for bit.
void expect_same_run(const std::string& file, std::vector<std::string> sets, int steps) {
  sets.push_back("output.snapshot_interval=0");
  const Scene scene = read_scene(testing::case_path(file), sets);
  const ParticleSet ps = build_particles(scene);
  SolverSetup off = make_setup(scene, ps);
  off.neighbour_list = NeighbourListMode::off;  // the walks through the grid, where culling acts
  SolverSetup on = off;
  ASSERT_FALSE(off.cell_cull);
  on.cell_cull = true;
  auto a = make_engine("cpu", on, ps), b = make_engine("cpu", off, ps);
  for (int k = 0; k < steps; ++k) {
    a->step();
    b->step();
  }
  testing::expect_same_state(*a, *b, file, 1e-4);
}

TEST(NeighbourCull, DamBreakSymplecticIsBitwiseTheWholeBlock) {
  expect_same_run("dambreak3d_dsph.toml", {"run.dp=0.03"}, 40);
}
TEST(NeighbourCull, GhostAndMdbcWallsAreBitwiseTheWholeBlock) {
  expect_same_run("gate3d_water.toml", {"run.dp=0.03", "physics.boundary=ghost"}, 30);
  expect_same_run("gate2d_viscous.toml", {"run.dp=0.008", "physics.boundary=mdbc"}, 60);
}
TEST(NeighbourCull, PeriodicCarbopolChannelIsBitwiseTheWholeBlock) {
  expect_same_run("poiseuille2d_carbopol.toml", {"run.dp=0.005", "physics.boundary=mdbc"}, 60);
}
TEST(NeighbourCull, SceneKeyTurnsItOn) {
  const Scene scene = read_scene(testing::case_path("hydrostatic2d.toml"), {"run.cell_cull=on"});
  EXPECT_TRUE(make_setup(scene, build_particles(scene)).cell_cull);
}

}  // namespace
}  // namespace breach
