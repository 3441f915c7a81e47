// Plane Poiseuille flow of a Newtonian fluid between DBC walls (PHYSICS.md 12.1, n = 1):
// the steady profile against u(z) = g_x / (2 nu) (b^2 - z^2) with the walls' surfaces at
// z = +-b. DBC is reported, not held to the 1 % of issue 3: its no-slip lies behind the
// wall surface (the "partly slipping" DBC wall of issue 6), so the channel flows as a wider
// one. mDBC and ghost walls (issue 6) are to meet 1 %.
#include <gtest/gtest.h>

#include <cctype>

#include <cmath>
#include <fstream>
#include <sstream>
#include <map>
#include <vector>

#include "tests/support/run_helpers.h"
#include "validation/probes.h"
#include "validation/reference_series.h"

namespace breach {
namespace {

struct NewtonianResult {
  double l2 = 0, umax_sim = 0, umax_exact = 0;
};

NewtonianResult run_newtonian(const std::vector<std::string>& extra) {
  NewtonianResult res;
  Scene scene;
  const RunResult r = testing::run_case_to_end("poiseuille2d_newtonian.toml", extra, [&](const HostSnapshot& snap,
                                                                                       const SolverSetup& s) {
    const double b = 0.05, g = s.gravity[0], nu = s.nu;
    double sum2 = 0;
    std::size_t n = 0;
    res.umax_exact = g / (2 * nu) * b * b;
    for (std::size_t i = 0; i < snap.size(); ++i) {
      if (snap.code[i] != kFluid) continue;
      const double z = snap.position[i].z, u = snap.velocity_density[i].x;
      const double exact = g / (2 * nu) * (b * b - z * z);
      sum2 += (u - exact) * (u - exact);
      res.umax_sim = std::max(res.umax_sim, u);
      ++n;
    }
    res.l2 = std::sqrt(sum2 / double(n)) / res.umax_exact;
  }, &scene);
  EXPECT_TRUE(r.completed) << r.error;
  EXPECT_EQ(r.particles_out, 0);
  std::printf("Poiseuille (Newtonian, %s, dp = b/20): L2 error %.4f of the centreline speed; centreline %.4f m/s "
              "vs exact %.4f m/s\n",
              scene.physics.boundary.c_str(), res.l2, res.umax_sim, res.umax_exact);
  return res;
}

TEST(Poiseuille, NewtonianWithDbcWallsReported) {
  const NewtonianResult r = run_newtonian({});
  // Measured 7.3 % (README.md); the bound catches a regression, it is not the target.
  EXPECT_LT(r.l2, 0.10);
  EXPECT_GT(r.umax_sim, r.umax_exact);  // DBC slips: the flow is faster than the no-slip solution
}

// mDBC no-slip (issue 6): within 1 %. Measured 0.64 % (t = 7.5 s, 3 diffusion times).
TEST(Poiseuille, NewtonianWithMdbcWallsWithinOnePercent) {
  const NewtonianResult r = run_newtonian({"physics.boundary=mdbc"});
  EXPECT_LT(r.l2, 0.01);
}

// mDBC with free-slip velocities in the inviscid terms and no-slip in the viscous one
// (mdbc_slip = no-slip-viscous, through the viscous velocity field). Measured 0.63 % (plain
// no-slip 0.64 %).
TEST(Poiseuille, NewtonianWithMdbcNoSlipViscousWithinOnePercent) {
  const NewtonianResult r = run_newtonian({"physics.boundary=mdbc", "physics.mdbc_slip=no-slip-viscous"});
  EXPECT_LT(r.l2, 0.01);
}

// Marrone ghosts (issue 6): no-slip in the viscous term through the ghosts' viscous velocity
// field; within 1 %. Measured 0.64 % (t = 7.5 s; the node velocity is the Shepard value: with
// the first-order corrected one, 1.65 %, see boundaries/ghost/ghost_pass.h).
TEST(Poiseuille, NewtonianWithGhostWallsWithinOnePercent) {
  const NewtonianResult r = run_newtonian({"physics.boundary=ghost"});
  EXPECT_LT(r.l2, 0.01);
}

// Ghost walls with the consistent pair of operators: the Morris term normalised by its kernel
// moment (0.978 on the lattice: the raw term is 2 % weak) and the no-slip velocity continued
// as a quadratic behind the wall (the mirror flips the profile's curvature). Either alone is
// worse than the default (1.31 %, 1.48 %): the default's 0.64 % is the mirror's extra drag
// offsetting the weak Morris term. Together, measured 0.043 % (centreline 0.04996 m/s vs
// 0.05; validation/results/ghost_noslip_quadratic.md). The bound is 4x the measurement; the
// default pair could not pass it.
TEST(Poiseuille, NewtonianWithGhostWallsNormalisedQuadraticWithinPointTwoPercent) {
  const NewtonianResult r = run_newtonian({"physics.boundary=ghost", "physics.viscous_moments=normalised",
                                           "physics.noslip_extrapolation=quadratic"});
  EXPECT_LT(r.l2, 0.002);
}

}  // namespace
}  // namespace breach

namespace breach {
namespace {

// PHYSICS.md 12.1: the Herschel-Bulkley plane Poiseuille profile, walls at |z| = b.
double hb_poiseuille(double z, double tau_y, double K, double n, double G, double b) {
  const double y0 = tau_y / G, c = n / (n + 1) * std::pow(G / K, 1 / n), e = (n + 1) / n;
  const double y = std::abs(z);
  return y <= y0 ? c * std::pow(b - y0, e) : c * (std::pow(b - y0, e) - std::pow(y - y0, e));
}

// The steady profile of a Herschel-Bulkley (or, with tau_y = 0, power-law) channel at the end
// of a run of `file` with `sets`: the L2 error against PHYSICS.md 12.1 relative to the exact
// centreline speed, the fastest layer's mean speed, and the plug half-width (the largest |z|
// of a particle layer moving at >= 97 % of that speed).
struct ChannelProfile {
  double l2 = 0, uc = 0, ue = 0, plug = 0, G = 0;
};

ChannelProfile run_channel(const std::string& file, const std::vector<std::string>& sets, double tau_y, double K,
                           double n) {
  const Scene scene = read_scene(testing::case_path(file), sets);
  RunOptions opt;
  opt.out_dir = testing::temp_dir("run");
  opt.backend = "cpu";
  opt.quiet = true;
  const double b = 0.05;
  ChannelProfile p;
  const RunResult r = run_scene(scene, opt, testing::probes_and([&](EngineBase& e, const SolverSetup& s) {
    if (e.time() < s.t_end - 1e-9) return;
    const HostSnapshot snap = e.snapshot();
    p.G = s.rho0 * s.gravity[0];
    p.ue = hb_poiseuille(0, tau_y, K, n, p.G, b);
    std::map<long, std::pair<double, int>> layers;  // z / (dp/2) -> (sum u, count)
    double sum2 = 0;
    std::size_t cnt = 0;
    for (std::size_t i = 0; i < snap.size(); ++i) {
      if (snap.code[i] != kFluid) continue;
      const double z = snap.position[i].z, u = snap.velocity_density[i].x;
      sum2 += std::pow(u - hb_poiseuille(z, tau_y, K, n, p.G, b), 2);
      ++cnt;
      auto& l = layers[std::lround(z / (0.5 * s.dp))];
      l.first += u;
      l.second += 1;
    }
    p.l2 = std::sqrt(sum2 / double(cnt)) / p.ue;
    for (const auto& [k, l] : layers) p.uc = std::max(p.uc, l.first / l.second);
    for (const auto& [k, l] : layers)
      if (l.first / l.second >= 0.97 * p.uc) p.plug = std::max(p.plug, std::abs(k * 0.5 * s.dp));
  }));
  EXPECT_TRUE(r.completed) << r.error;
  EXPECT_EQ(r.particles_out, 0);
  return p;
}

// The paper's Carbopol in a body-force driven channel (cases/poiseuille2d_carbopol.toml),
// here at dp = 5 mm (b/10) to 1.5 s (steady: the L2 changes by 2e-4 over the last 0.25 s), so
// that CI affords it; finer runs are recorded in validation/results (README.md). At b/10 the
// profile is far from the exact one (issue 3's 3 % needs b/40); what these tests check is
// that the engine solves the discrete equations it means to: the steady state of those
// equations, solved layer by layer by validation/scripts/poiseuille_layer_model.py (which
// shares no code with Breach), has L2 28.62 % with DualSPHysics' operators (raw moments,
// midpoint mirror) and 21.18 % with normalised moments and the distance mirror.
struct CarbopolCase {
  const char* name;
  std::vector<std::string> sets;
  double model_l2;  // validation/scripts/poiseuille_layer_model.py --dp b/10
};

void run_carbopol(const CarbopolCase& c) {
  const double tau_y = 57.12;
  std::vector<std::string> sets = {"output.snapshot_interval=0", "run.dp=0.005", "run.t_end=1.5"};
  sets.insert(sets.end(), c.sets.begin(), c.sets.end());
  const ChannelProfile p = run_channel("poiseuille2d_carbopol.toml", sets, tau_y, 15.35, 0.42);
  std::printf("Poiseuille (Carbopol HB, DBC, SPH rate, Morris, %s, dp = b/10, t = 1.5 s): L2 error %.4f of the exact "
              "centreline speed (layer model %.4f); centreline %.4f m/s vs exact %.4f; plug half-width %.4f m vs "
              "tau_y/G = %.4f m\n",
              c.name, p.l2, c.model_l2, p.uc, p.ue, p.plug, tau_y / p.G);
  EXPECT_NEAR(p.l2, c.model_l2, 0.005);
  EXPECT_GT(p.uc, 0.5 * p.ue);
}

TEST(Poiseuille, CarbopolHerschelBulkleyMatchesLayerModel) {
  run_carbopol({"raw moments, midpoint mirror", {}, 0.2862});
}

TEST(Poiseuille, CarbopolNormalisedMomentsDistanceMirrorMatchesLayerModel) {
  run_carbopol({"normalised moments, distance mirror",
                {"physics.viscous_moments=normalised", "physics.wall_mirror=distance"}, 0.2118});
}

// The Newtonian channel through the non-Newtonian path (cases/poiseuille2d_newtonian_law.toml:
// a power law of n = 1, DBC walls, b/20, 7.5 s = 3 diffusion times): issue 3's 1 % for a
// Newtonian Poiseuille flow with DBC walls holds with normalised kernel moments and the
// distance mirror (0.15 %); DualSPHysics' operators give 1.16 % (validation/results/poiseuille_moments.md).
TEST(Poiseuille, NewtonianThroughTheLawWithinOnePercent) {
  const ChannelProfile p = run_channel("poiseuille2d_newtonian_law.toml",
                                       {"output.snapshot_interval=0", "physics.viscous_moments=normalised",
                                        "physics.wall_mirror=distance"},
                                       0, 1.0, 1.0);
  std::printf("Poiseuille (Newtonian through the law path, DBC, normalised moments, distance mirror, b/20, 7.5 s): "
              "L2 error %.4f of the exact centreline speed; centreline %.5f m/s vs exact %.5f\n",
              p.l2, p.uc, p.ue);
  EXPECT_LT(p.l2, 0.01);
}

// The power-law fluid of cases/poiseuille2d_powerlaw.toml (the Carbopol's K and n without
// its yield stress; PHYSICS.md 12.1 with tau_y = 0), DBC walls, at dp = 5 mm (b/10) to 1 s:
// steady from 0.6 s (L2 0.0253 at 0.6 s, 0.0257 at 1 s, 0.0255 at 2 s). Issue 3's 2 % needs
// b/20 (1.2 %, validation/results/poiseuille_shear_instability.md); this bound catches a
// regression.
TEST(Poiseuille, PowerLawAtTenthOfHalfWidth) {
  const ChannelProfile p = run_channel("poiseuille2d_powerlaw.toml",
                                       {"output.snapshot_interval=0", "run.dp=0.005", "run.t_end=1.0"}, 0, 15.35, 0.42);
  std::printf("Poiseuille (power law, DBC, SPH rate, Morris, dp = b/10, t = 1 s): L2 error %.4f of the exact "
              "centreline speed; centreline %.5f m/s vs exact %.5f\n",
              p.l2, p.uc, p.ue);
  EXPECT_LT(p.l2, 0.03);
}

}  // namespace
}  // namespace breach

namespace breach {
namespace {

// Plane Couette flow (PHYSICS.md 12.3; cases/couette2d_carbopol.toml): the fluid's drag on
// the moving lid, averaged over the last half of the run (t > 0.15 s, steady after
// ~0.05 s), against the exact wall shear stress. mDBC walls.
double couette_wall_stress(const std::vector<std::string>& sets, bool newtonian_law = false) {
  const std::string path = testing::case_path("couette2d_carbopol.toml");
  std::ifstream f(path);
  std::stringstream text;
  text << f.rdbuf();
  std::string t = text.str();
  if (newtonian_law) {  // the same channel with a power law of n = 1: a Newtonian fluid through the law path
    const auto b = t.find("rheology = \"herschel-bulkley\"");
    const auto e = t.find("eta_max", b);
    t = t.substr(0, b) + "rheology = \"power-law\"\nK = 10.0\nn = 1.0\n" + t.substr(e);
  }
  const Scene scene = read_scene_string(t, path, sets);
  RunOptions opt;
  std::string tag = newtonian_law ? "couette_newtonian" : "couette_carbopol";
  for (const auto& x : sets)  // one folder per variant: ctest runs the tests in parallel
    for (const char c : x) tag += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  opt.out_dir = testing::temp_dir(tag);
  opt.backend = "cpu";
  opt.quiet = true;
  const RunResult r = run_scene(scene, opt, validation::scene_probes());
  EXPECT_TRUE(r.completed) << r.error;
  EXPECT_EQ(r.particles_out, 0);
  const auto s = validation::read_series_csv(opt.out_dir + "/probes/lid_drag.csv");
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < s.t.size(); ++k)
    if (s.t[k] > 0.15) {
      sum += s.v[k];
      ++n;
    }
  const double L = scene.domain.max[0] - scene.domain.min[0];
  return -sum / n / L;  // Pa: the lid is dragged back by the fluid
}

// A Newtonian fluid through the law path (power law, n = 1, K = 10 Pa s): tau_w = K U / H
// = 100 Pa. Measured 99.37 Pa (-0.6 %).
TEST(Couette, NewtonianWallStressWithMdbcWithinOnePercent) {
  const double tau = couette_wall_stress({}, true);
  std::printf("Couette (Newtonian law, mDBC): wall shear stress %.3f Pa vs exact 100 Pa\n", tau);
  EXPECT_NEAR(tau, 100.0, 1.0);
}

// physics.wall_viscous_velocity = "rest" (DualSPHysics' NN fork: every wall mirrored as if at
// rest in the viscous terms and the velocity gradient). DBC walls, the Newtonian law: with
// the lid's true velocity the fluid drags it back (tau_w = 100 Pa exactly; DBC's midpoint
// mirror reads 98.4 Pa); with the walls at rest the lid shears nothing and the fluid stays
// still, so the drag is gone, whatever the lid's speed. What the rising gate of the study's
// runs did to the gel.
TEST(Couette, WallsAtRestInTheViscousTermsDragNothing) {
  const double moving = couette_wall_stress({"physics.boundary=dbc"}, true);
  const double rest = couette_wall_stress({"physics.boundary=dbc", "physics.wall_viscous_velocity=rest"}, true);
  std::printf("Couette (Newtonian law, DBC): wall shear stress %.3f Pa with the lid's velocity, %.3g Pa with the "
              "walls at rest in the viscous terms (exact 100 Pa)\n",
              moving, rest);
  EXPECT_GT(moving, 50.0);
  EXPECT_LT(std::abs(rest), 0.01 * moving);
}

// The paper's Carbopol: tau_w = tau_y + K (U/H)^n = 97.49 Pa (issue 3: within 3 %), SPH
// shear rate. Measured 96.81 Pa (-0.7 %) since the walls compute their own rate and viscosity
// (session 3; it was 110.5 Pa, +13 %, when wall particles took the fluid's viscosity).
TEST(Couette, CarbopolWallStressWithMdbcWithinThreePercent) {
  const double tau = couette_wall_stress({});
  const double exact = 57.12 + 15.35 * std::pow(10.0, 0.42);
  std::printf("Couette (Carbopol HB, mDBC, SPH rate): wall shear stress %.3f Pa vs exact %.3f Pa (%.1f %%)\n", tau,
              exact, 100 * (tau / exact - 1));
  EXPECT_NEAR(tau, exact, 0.03 * exact);
}

// The same with the pairwise finite-difference (FDA) rate: measured 106.77 Pa (+9.5 %), outside
// the 3 % target. Reported, not hidden (issue 3); the bound guards the measured level.
TEST(Couette, CarbopolWallStressFdaRateReported) {
  const double tau = couette_wall_stress({"physics.shear_rate=fda"});
  const double exact = 57.12 + 15.35 * std::pow(10.0, 0.42);
  std::printf("Couette (Carbopol HB, mDBC, FDA rate): wall shear stress %.3f Pa vs exact %.3f Pa (%.1f %%; "
              "issue 3 target 3 %%: %s)\n",
              tau, exact, 100 * (tau / exact - 1), std::abs(tau / exact - 1) <= 0.03 ? "met" : "not met");
  EXPECT_NEAR(tau, exact, 0.12 * exact);
}

}  // namespace
}  // namespace breach
