// Particle shifting (core/physics/shifting.h, PHYSICS.md 6) on a 2D box of fluid, periodic in
// x and z, translating at 0.1 m/s without gravity: a uniform flow in which only the particle
// arrangement can change.
//  * On the exact lattice grad C = 0 by symmetry: shifting moves no particle (beyond
//    rounding) relative to the same run without it.
//  * From a lattice whose particles were displaced at random by up to 0.2 dp, shifting
//    restores the order (the spread of nearest-neighbour distances falls well below the
//    unshifted run's).
//  * Off, no buffer is allocated (the bytes per particle equal the estimate without it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/scene/geometry.h"
#include "core/scene/scene_reader.h"
#include "core/solver/engine_base.h"
#include "core/solver/setup.h"

namespace breach {
namespace {

constexpr double kL = 0.2, kDp = 0.01;

Scene box_scene(const std::string& shifting) {
  const std::string text = R"(
[domain]
dim = 2
min = [0, 0, 0]
max = [0.2, 0, 0.2]
periodic = ["x", "z"]

[run]
dp = 0.01
t_end = 1.0

[physics]
gravity = [0, 0, 0]
speed_of_sound = 10.0
initial_density = "uniform"
shifting = ")" + shifting + R"("

[[fluid]]
min = [0, 0, 0]
max = [0.2, 0, 0.2]

[output]
snapshot_interval = 0
)";
  return read_scene_string(text, "shifting_box.toml");
}

double periodic_d(double a, double b) {
  double d = std::fabs(a - b);
  return std::min(d, kL - d);
}

// Relative spread (std / mean) of every particle's nearest-neighbour distance.
double nn_spread(const std::vector<Real4>& pos) {
  std::vector<double> nn;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    double best = 1e30;
    for (std::size_t j = 0; j < pos.size(); ++j) {
      if (i == j) continue;
      const double dx = periodic_d(pos[i].x, pos[j].x), dz = periodic_d(pos[i].z, pos[j].z);
      best = std::min(best, dx * dx + dz * dz);
    }
    nn.push_back(std::sqrt(best));
  }
  double m = 0, v = 0;
  for (double d : nn) m += d;
  m /= double(nn.size());
  for (double d : nn) v += (d - m) * (d - m);
  return std::sqrt(v / double(nn.size())) / m;
}

// Runs `steps` steps from the box's lattice, displaced at random by up to `jitter` dp,
// every particle moving at 0.1 m/s in x; returns the final positions (by id).
std::vector<Real4> run_box(const std::string& shifting, double jitter, int steps, std::vector<Real4>* start = nullptr) {
  const Scene scene = box_scene(shifting);
  const ParticleSet ps = build_particles(scene);
  const SolverSetup s = make_setup(scene, ps);
  auto e = make_engine("cpu", s, ps);
  EngineState st = e->save_state();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-jitter * kDp, jitter * kDp);
  // Displacements by particle id, so that both runs of a comparison start alike.
  std::vector<std::pair<double, double>> d(st.id.size());
  for (auto& x : d) x = {u(rng), u(rng)};
  for (std::size_t k = 0; k < st.position.size(); ++k) {
    st.position[k].x += real(d[st.id[k]].first);
    st.position[k].z += real(d[st.id[k]].second);
    st.velocity_density[k].x = real(0.1);
  }
  e->restore_state(st);
  auto by_id = [](const EngineState& es) {
    std::vector<Real4> p(es.position.size());
    for (std::size_t k = 0; k < es.position.size(); ++k) p[es.id[k]] = es.position[k];
    return p;
  };
  if (start) *start = by_id(e->save_state());
  for (int k = 0; k < steps; ++k) e->step();
  return by_id(e->save_state());
}

TEST(Shifting, ExactLatticeIsNotMoved) {
  const auto a = run_box("full", 0.0, 50), b = run_box("none", 0.0, 50);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max({worst, periodic_d(a[i].x, b[i].x), periodic_d(a[i].z, b[i].z)});
  EXPECT_LT(worst, 1e-4 * kDp) << "shifting moved a particle of the exact lattice by " << worst / kDp << " dp";
}

TEST(Shifting, RestoresOrderOfADisplacedLattice) {
  std::vector<Real4> start;
  const auto shifted = run_box("full", 0.2, 400, &start);
  const auto plain = run_box("none", 0.2, 400);
  const double s0 = nn_spread(start), s1 = nn_spread(shifted), s2 = nn_spread(plain);
  std::printf("nearest-neighbour spread: start %.4f, shifted %.4f, unshifted %.4f\n", s0, s1, s2);
  // Measured (CPU): 0.108 at the start, 0.042 after 400 shifted steps, and unchanged without
  // shifting (every particle moves with the same velocity, so the density and the pressure
  // stay uniform and nothing rearranges the particles).
  EXPECT_GT(s0, 0.05);
  EXPECT_LT(s1, 0.5 * s2) << "spread at start " << s0 << ", shifted " << s1 << ", unshifted " << s2;
  EXPECT_LT(s1, 0.5 * s0) << "spread at start " << s0 << ", shifted " << s1;
}

TEST(Shifting, OffAllocatesNothing) {
  const Scene on_scene = box_scene("full"), off_scene = box_scene("none");
  const ParticleSet ps = build_particles(off_scene);
  const SolverSetup on = make_setup(on_scene, ps), off = make_setup(off_scene, ps);
  auto a = make_engine("cpu", on, ps), b = make_engine("cpu", off, ps);
  EXPECT_EQ(a->bytes_per_particle(), b->bytes_per_particle() + 16);
  EXPECT_EQ(b->bytes_per_particle(), estimate_bytes_per_particle(off, uses_neighbour_list(off, kCpuNeighbourListDefault)));
  EXPECT_EQ(a->bytes_per_particle(), estimate_bytes_per_particle(on, uses_neighbour_list(on, kCpuNeighbourListDefault)));
  const auto fx = on.active_effects();
  EXPECT_NE(std::find(fx.begin(), fx.end(), "shifting:full(A=-2,tfs=0)"), fx.end());
}

}  // namespace
}  // namespace breach
