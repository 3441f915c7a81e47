// The compressed hydrostatic start (physics.initial_density = "hydrostatic-compressed";
// compress_hydrostatic in core/solver/setup.h): each column of fluid nodes is compressed so that
// a particle's volume m / rho is its spacing, and every particle carries the Tait density of the
// weight above it. Checked against an independent quadrature of rho0 / rho, and through the
// engine (the densities must survive the initial-density pass).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "core/scene/geometry.h"
#include "core/solver/engine_base.h"
#include "core/solver/run.h"
#include "core/solver/setup.h"
#include "tests/support/run_helpers.h"

namespace breach {
namespace {

// rho(depth) from the EOS p = B ((rho / rho0)^gamma - 1) = rho0 g depth, solved by bisection
// (not the closed form the code uses).
double tait_density(const SolverSetup& s, double depth) {
  const double g = std::abs(s.gravity[2]);
  const double p = s.rho0 * g * depth;
  double lo = s.rho0, hi = 1.1 * s.rho0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (s.b_eos * (std::pow(mid / s.rho0, s.gamma) - 1) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// integral_{a}^{b} rho0 / rho(surface_z - z) dz by composite Simpson on 2000 intervals.
double simpson_lift(const SolverSetup& s, double a, double b) {
  const int n = 2000;
  const double dz = (b - a) / n;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double z = a + k * dz;
    const double f = s.rho0 / tait_density(s, std::max(0.0, s.surface_z - z));
    sum += (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2)) * f;
  }
  return sum * dz / 3;
}

// A water column on a stepped bed: two columns of nodes, one from z = 0, one from z = 0.1 m,
// both up to 0.5 m (surface 0.5 m), dp 0.02 m, c0 = 20 m/s (a soft fluid: rho is 1.2 % above
// rho0 at the bed, large enough to see), plus a wall node that must not move.
struct Column {
  SolverSetup s;
  ParticleSet ps;
  Column() {
    s.dim = 2;
    s.dp = 0.02;
    s.rho0 = 1000;
    s.gamma = 7;
    s.c0 = 20;
    s.b_eos = s.c0 * s.c0 * s.rho0 / s.gamma;
    s.gravity = {0, 0, -9.81};
    s.surface_z = 0.5;
    for (int k = 0; k < 25; ++k) add({0.01, 0, (k + 0.5) * s.dp}, kFluid);
    for (int k = 5; k < 25; ++k) add({0.03, 0, (k + 0.5) * s.dp}, kFluid);
    add({0.01, 0, -0.01}, kFixedWall);
  }
  void add(Vec3d x, code_t c) {
    ps.position.push_back(x);
    ps.code.push_back(c);
    (c == kFluid ? ps.n_fluid : ps.n_wall) += 1;
  }
};

TEST(HydrostaticStart, EachColumnKeepsItsBottomAndSpacingIsVolume) {
  Column c;
  std::vector<Vec3d> x;
  std::vector<double> rho;
  compress_hydrostatic(c.s, c.ps, x, rho);
  ASSERT_EQ(x.size(), c.ps.size());
  for (std::size_t i = 0; i < c.ps.size(); ++i) {
    const Vec3d& x0 = c.ps.position[i];
    EXPECT_EQ(x[i][0], x0[0]);
    EXPECT_EQ(x[i][1], x0[1]);
    if (c.ps.code[i] != kFluid) {
      EXPECT_EQ(x[i][2], x0[2]) << "a wall node moved";
      EXPECT_EQ(rho[i], 0.0);
      continue;
    }
    const double zb = x0[0] < 0.02 ? 0.0 : 0.1;
    // Position: the cell bottom plus the compressed height of the material below the node.
    EXPECT_NEAR(x[i][2], zb + simpson_lift(c.s, zb, x0[2]), 1e-9) << "node at s = " << x0[2];
    EXPECT_LT(x[i][2], x0[2] + 1e-15);
    // Density: the EOS gives the weight of the fluid above the node's material height.
    EXPECT_NEAR(rho[i], tait_density(c.s, c.s.surface_z - x0[2]), 1e-9 * c.s.rho0);
  }
  // Spacing equals volume: between neighbouring nodes of a column, dz = dp rho0 / rho at the
  // midpoint (to the curvature of 1/rho over one dp).
  std::map<double, std::vector<std::pair<double, double>>> col;  // x -> (z, rho)
  for (std::size_t i = 0; i < c.ps.size(); ++i)
    if (c.ps.code[i] == kFluid) col[x[i][0]].push_back({x[i][2], rho[i]});
  for (auto& [cx, nodes] : col) {
    std::sort(nodes.begin(), nodes.end());
    for (std::size_t k = 1; k < nodes.size(); ++k) {
      const double dz = nodes[k].first - nodes[k - 1].first;
      const double vol = c.s.dp * c.s.rho0 * 0.5 * (1 / nodes[k].second + 1 / nodes[k - 1].second);
      EXPECT_NEAR(dz, vol, 1e-6 * c.s.dp) << "column x = " << cx << ", node " << k;
    }
  }
  // The column shortens by about H * g H / (2 c0^2) (first order in the compression; the
  // second order takes 3 % off here).
  const auto& full = col[0.01];
  const double top_shift = c.ps.position[24][2] - full.back().first;
  const double H = 0.5, g = 9.81;
  EXPECT_NEAR(top_shift, H * g * H / (2 * c.s.c0 * c.s.c0), 0.05 * H * g * H / (2 * c.s.c0 * c.s.c0));
}

TEST(HydrostaticStart, WithoutGravityNothingMoves) {
  Column c;
  c.s.gravity = {0, 0, 0};
  std::vector<Vec3d> x;
  std::vector<double> rho;
  compress_hydrostatic(c.s, c.ps, x, rho);
  for (std::size_t i = 0; i < c.ps.size(); ++i) {
    EXPECT_EQ(x[i][2], c.ps.position[i][2]);
    if (c.ps.code[i] == kFluid) {
      EXPECT_EQ(rho[i], c.s.rho0);
    }
  }
}

// Through the engine: with the scene key the t = 0 state holds the compressed positions and
// their densities (the initial-density pass must not overwrite them with the lattice profile),
// and the lattice start is unchanged by the option's existence.
TEST(HydrostaticStart, EngineStartsFromTheCompressedColumn) {
  for (const char* init : {"hydrostatic-compressed", "hydrostatic"}) {
    const Scene scene = read_scene(testing::case_path("hydrostatic2d.toml"),
                                   {std::string("physics.initial_density=") + init, "run.dp=0.05", "wall.0.layers=2"});
    const ParticleSet ps = build_particles(scene);
    const SolverSetup s = make_setup(scene, ps);
    std::vector<Vec3d> x;
    std::vector<double> rho;
    compress_hydrostatic(s, ps, x, rho);
    const bool compressed = std::string(init) == "hydrostatic-compressed";
    // expected per column (x to a micrometre): (z, density) of its nodes
    std::map<long, std::vector<std::pair<double, double>>> expect;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.code[i] == kFluid) {
        const double z = compressed ? x[i][2] : ps.position[i][2];
        const double d = std::max(0.0, s.surface_z - ps.position[i][2]);
        expect[std::lround(x[i][0] * 1e6)].push_back(
            {z, compressed ? rho[i] : s.rho0 * std::pow(1 + s.rho0 * 9.81 * d / s.b_eos, 1 / s.gamma)});
      }
    auto e = make_engine("cpu", s, ps);
    const HostSnapshot snap = e->snapshot();
    std::size_t matched = 0;
    for (std::size_t i = 0; i < snap.size(); ++i) {
      if (snap.code[i] != kFluid) continue;
      const auto col = expect.find(std::lround(double(snap.position[i].x) * 1e6));
      ASSERT_NE(col, expect.end()) << init << ": no column at x = " << snap.position[i].x;
      const double z = snap.position[i].z;
      const auto near = std::min_element(col->second.begin(), col->second.end(), [&](const auto& a, const auto& b) {
        return std::abs(a.first - z) < std::abs(b.first - z);
      });
      EXPECT_NEAR(near->first, z, 1e-6) << init << ": fluid particle at z = " << z << " not where expected";
      EXPECT_NEAR(snap.velocity_density[i].w, near->second, 2e-4) << init;
      ++matched;
    }
    EXPECT_EQ(matched, ps.n_fluid);
  }
}

}  // namespace
}  // namespace breach
