// Hydrostatic tank at rest with DBC walls, 2D and 3D (PHYSICS.md 12.4): after settling the
// pressure profile follows rho g (H - z); no particle leaves; kinetic energy decays.
//
// DBC's known error: the repulsive boundary layer holds the fluid about one smoothing
// length off the walls and the pressure in the first h above the bed is noisy. We compare
// the interior profile (from 2h above the bed to 2h below the surface), where Shepard
// interpolation has a full kernel support of fluid, and state the measured errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/support/run_helpers.h"

namespace breach {
namespace {

struct Result {
  double max_profile_error = 0;  // max |p - rho g (H - z)| / (rho g H) in the interior
  double ke_peak = 0, ke_end = 0;
  double vmax_run = 0;           // max fluid speed over every observation, m/s
  double vmax_end = 0;           // max fluid speed at the end, m/s
  double celerity = 0;           // sqrt(g H)
  double potential_scale = 0;    // M g H of the column
  std::int64_t out = 0;
  double min_fluid_z = 1e9, fluid_x_lo = 1e9, fluid_x_hi = -1e9;
  double gap_dp = 0;             // mean height of the lowest fluid layer above the bed, in dp
  double bed_pressure_error = 0; // max |p - rho g (H - z)| / (rho g H) of the lowest layer, away from corners
  double wall_pressure_error = 0;  // the same for the first wall layer under the bed (z in (-dp, 0))
  std::int64_t wall_contacts = 0;  // times the wall-contact clamp acted (mDBC, ghost; 0 at rest)
};

Result run_tank(const std::string& file, double centre_x, double centre_y, double tank_x,
                std::vector<std::string> sets = {}) {
  sets.push_back("output.snapshot_interval=0");
  const Scene scene = read_scene(testing::case_path(file), sets);
  RunOptions opt;
  opt.out_dir = testing::temp_dir(file);
  opt.backend = "cpu";
  opt.quiet = true;
  Result res;
  const RunResult r = run_scene(scene, opt, testing::probes_and([&](EngineBase& e, const SolverSetup& s) {
    const HostSnapshot snap = e.snapshot();
    const double ke = testing::kinetic_energy(snap, s.mass_fluid);
    res.ke_peak = std::max(res.ke_peak, ke);
    res.ke_end = ke;
    res.vmax_end = 0;
    for (std::size_t i = 0; i < snap.size(); ++i)
      if (snap.code[i] == kFluid) {
        const auto& v = snap.velocity_density[i];
        res.vmax_end = std::max(res.vmax_end, std::sqrt(double(v.x) * v.x + double(v.y) * v.y + double(v.z) * v.z));
      }
    res.vmax_run = std::max(res.vmax_run, res.vmax_end);
    res.celerity = std::sqrt(std::abs(s.gravity[2]) * s.surface_z);
    if (e.time() < s.t_end - 1e-9) return;
    res.wall_contacts = e.wall_contacts();
    // Final state: pressure profile along the vertical centre line.
    const double g = std::abs(s.gravity[2]), H = s.surface_z;
    std::vector<Vec3d> pts;
    for (double z = 2 * s.h; z <= H - 2 * s.h; z += 0.5 * s.dp) pts.push_back({centre_x, centre_y, z});
    const auto samples = e.sample(pts);
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const double exact = s.rho0 * g * (H - pts[k][2]);
      res.max_profile_error = std::max(res.max_profile_error, std::abs(samples[k].pressure - exact) / (s.rho0 * g * H));
    }
    double mass = 0;
    for (std::size_t i = 0; i < snap.size(); ++i) {
      if (snap.code[i] != kFluid) continue;
      mass += s.mass_fluid;
      res.min_fluid_z = std::min(res.min_fluid_z, double(snap.position[i].z));
      res.fluid_x_lo = std::min(res.fluid_x_lo, double(snap.position[i].x));
      res.fluid_x_hi = std::max(res.fluid_x_hi, double(snap.position[i].x));
    }
    res.potential_scale = mass * g * H;
    // The fluid-wall gap and the pressure along the bed: the lowest fluid layer (particles
    // within dp/2 of the lowest), more than 2h from the side walls.
    double zsum = 0, n = 0;
    for (std::size_t i = 0; i < snap.size(); ++i) {
      const auto& x = snap.position[i];
      if (snap.code[i] != kFluid || x.z > res.min_fluid_z + 0.5 * s.dp) continue;
      if (x.x < 2 * s.h || x.x > tank_x - 2 * s.h) continue;
      if (s.dim == 3 && (x.y < 2 * s.h || x.y > tank_x - 2 * s.h)) continue;  // square 3D tanks
      zsum += x.z;
      n += 1;
      res.bed_pressure_error = std::max(res.bed_pressure_error,
                                        std::abs(snap.pressure[i] - s.rho0 * g * (H - x.z)) / (s.rho0 * g * H));
    }
    res.gap_dp = n > 0 ? zsum / n / s.dp : 0;
    // The wall's own pressure (meaningful for modules that give wall particles fluid-like
    // values: mDBC, ghost): the first layer under the bed, more than 2h from the side walls.
    for (std::size_t i = 0; i < snap.size(); ++i) {
      const auto& x = snap.position[i];
      if (snap.code[i] != kFixedWall || x.z >= 0 || x.z < -s.dp) continue;
      if (x.x < 2 * s.h || x.x > tank_x - 2 * s.h) continue;
      if (s.dim == 3 && (x.y < 2 * s.h || x.y > tank_x - 2 * s.h)) continue;
      res.wall_pressure_error = std::max(res.wall_pressure_error,
                                         std::abs(snap.pressure[i] - s.rho0 * g * (H - x.z)) / (s.rho0 * g * H));
    }
  }));
  EXPECT_TRUE(r.completed) << r.error;
  res.out = r.particles_out;
  std::printf("%s: max fluid speed over the run %.3g m/s = %.2e sqrt(gH), at the end %.3g m/s = %.2e sqrt(gH)\n",
              file.c_str(), res.vmax_run, res.vmax_run / res.celerity, res.vmax_end, res.vmax_end / res.celerity);
  std::printf("%s: max interior pressure error %.4f rho g H; KE peak %.3g J, end %.3g J (M g H = %.3g J); "
              "lowest fluid z %.4f m, fluid x in [%.4f, %.4f] (tank 0..%.2f m)\n",
              file.c_str(), res.max_profile_error, res.ke_peak, res.ke_end, res.potential_scale, res.min_fluid_z,
              res.fluid_x_lo, res.fluid_x_hi, tank_x);
  std::printf("%s: lowest fluid layer %.3f dp above the bed (a perfect wall: 0.5 dp); its pressure within %.4f rho g H; "
              "first wall layer's pressure within %.4f rho g H; wall contacts %lld\n",
              file.c_str(), res.gap_dp, res.bed_pressure_error, res.wall_pressure_error,
              static_cast<long long>(res.wall_contacts));
  return res;
}

void expect_at_rest(const Result& r, double tank_x) {
  EXPECT_EQ(r.out, 0) << "particles left the domain";
  // No fluid particle inside or behind a wall (wall surfaces at x = 0, x = tank_x, z = 0).
  EXPECT_GT(r.min_fluid_z, 0.0);
  EXPECT_GT(r.fluid_x_lo, 0.0);
  EXPECT_LT(r.fluid_x_hi, tank_x);
  // Stated DBC accuracy in the interior: within 3 % of rho g H.
  EXPECT_LT(r.max_profile_error, 0.03);
  // At rest after settling: spurious currents below 1 % of the wave celerity sqrt(g H) at
  // the end, kinetic energy negligible against the column's potential energy scale.
  // Measured (README.md): the 3D start-up transient reaches 2 % of sqrt(g H) and decays to
  // half its peak energy in 1 s; in 2D, with artificial viscosity alpha = 0.01, DBC keeps a
  // slow shear drift of interior lattice layers of order 1e-3 sqrt(g H) that does not decay
  // within 2 s. So a monotonic decay of kinetic energy is not claimed here.
  EXPECT_LT(r.vmax_end, 0.01 * r.celerity);
  EXPECT_LT(r.ke_end, 1e-5 * r.potential_scale);
}

TEST(Hydrostatic, Tank2DWithDbc) { expect_at_rest(run_tank("hydrostatic2d.toml", 0.5, 0.0, 1.0), 1.0); }
// mDBC (issue 6; its default no-slip-wall mode): the same tank; the lowest fluid layer rests
// at the wall surface's half-spacing (gap <= 0.6 dp) and the bed pressure follows
// rho g (H - z). Measured (dp 0.02 m, 2 s, the compressed start of the scene): gap 0.50 dp,
// bed-row pressure within 0.93 % of rho g H, first wall layer 1.01 % (from the lattice start,
// physics.initial_density = "hydrostatic": 1.30 % and 1.38 %; DBC: 0.50 dp, 0.91 %: with
// walls initialised to the hydrostatic profile DBC shows no gap here either).
TEST(Hydrostatic, Tank2DWithMdbc) {
  const Result r = run_tank("hydrostatic2d.toml", 0.5, 0.0, 1.0, {"physics.boundary=mdbc"});
  expect_at_rest(r, 1.0);
  EXPECT_LE(r.gap_dp, 0.6);
  EXPECT_LT(r.bed_pressure_error, 0.0125);
  EXPECT_EQ(r.wall_contacts, 0) << "the wall pressure holds a tank at rest off the wall: the clamp must not act";
}
// physics.boundary_update = "predictor" (the Symplectic corrector reuses the predictor's
// boundary values, as DualSPHysics does): the same tank and the same bounds for mDBC and ghost
// walls. The walls' values then lag the fluid by half a step, which at rest is nothing.
// The bounds are the every-pass tests' (Tank2DWithMdbc, Tank2DWithGhost); mDBC's first wall
// layer, which Tank2DWithMdbc only reports (1.01 %), gets its bed row's 1.25 %. Measured with
// "predictor" (CPU, session 18): mDBC bed row 0.92 %, wall layer 1.01 %; ghost 0.89 %, 0.88 %.
void expect_predictor_update_at_rest(const std::string& module, double bed_bound, double wall_bound) {
  const Result r = run_tank("hydrostatic2d.toml", 0.5, 0.0, 1.0,
                            {"physics.boundary=" + module, "physics.boundary_update=predictor"});
  expect_at_rest(r, 1.0);
  EXPECT_LE(r.gap_dp, 0.6) << module;
  EXPECT_EQ(r.wall_contacts, 0) << module;
  EXPECT_LE(r.bed_pressure_error, bed_bound) << module;
  EXPECT_LE(r.wall_pressure_error, wall_bound) << module;
}
TEST(Hydrostatic, Tank2DWithMdbcPredictorUpdate) { expect_predictor_update_at_rest("mdbc", 0.0125, 0.0125); }
TEST(Hydrostatic, Tank2DWithGhostPredictorUpdate) { expect_predictor_update_at_rest("ghost", 0.01, 0.01); }
// DBC in 3D at dp 0.025 m (the module tests below use 0.02 m; DBC's at-rest checks hold at
// either, and this keeps CI's time down: 0.4x the cost).
TEST(Hydrostatic, Tank3DWithDbc) {
  expect_at_rest(run_tank("hydrostatic3d.toml", 0.15, 0.15, 0.3, {"run.dp=0.025"}), 0.3);
}
// The 3D tank of issue 6 (dp 0.02 m, 1 s, h = sqrt(3) dp: the kernel's gradient moment is
// 0.9975 here, so the fluid's own discretisation error is small, unlike the 2D tank below).
// Errors against rho g (H - z) with H the still-water height (the column's weight over the
// bed). Ghosts with the free-slip inviscid velocity (the default until session 24): measured
// gap 0.50 dp, bed row within 0.84 %, first wall layer 0.84 % (the lattice start: 0.85 % and
// 0.95 %); with the wall's velocity, today's default, 0.76 % and 0.82 % at 2 s
// (validation/results/cpu-2026-12-18/hydrostatic_compressed_start.md).
TEST(Hydrostatic, Tank3DWithGhostWithinOnePercent) {
  const Result r = run_tank("hydrostatic3d.toml", 0.15, 0.15, 0.3, {"physics.boundary=ghost"});
  expect_at_rest(r, 0.3);
  EXPECT_EQ(r.wall_contacts, 0);
  EXPECT_LE(r.gap_dp, 0.6);
  EXPECT_LE(r.bed_pressure_error, 0.01);
  EXPECT_LE(r.wall_pressure_error, 0.01);
}
// mDBC with free-slip velocities in the inviscid terms (mdbc_slip = no-slip-viscous; the
// viscous terms, absent here, would see no-slip). DualSPHysics' classic no-slip (mdbc_slip =
// no-slip) lets the fluid creep into the tank's vertical edges and the bed pressure drift 5 %
// low by 1 s, the default no-slip-wall 2.4 % (validation/boundaries.md); this mode nearly
// holds the tank at rest. The 1 % target of issue 6
// is NOT MET at this dp: measured gap 0.50 dp, bed row within 1.16 %, first wall layer 1.31 %
// (the lattice start: 1.23 %, 1.37 %; plain no-slip: 0.47 dp, 4.6 %, 5.9 %; ghosts 0.84 %,
// 0.84 %); at dp 10 and 5 mm: validation/boundaries.md, "The 3D tank against resolution". The
// test guards the measured level (1.45 %) and prints the target's state.
TEST(Hydrostatic, Tank3DWithMdbcNoSlipViscousReported) {
  const Result r = run_tank("hydrostatic3d.toml", 0.15, 0.15, 0.3,
                            {"physics.boundary=mdbc", "physics.mdbc_slip=no-slip-viscous"});
  // Not quite at rest: the largest fluid speed at 1 s is 0.023 m/s = 1.6 % of sqrt(g H)
  // (DBC and ghost: below 1 %), so the end-state speed bound is 2 % here; the rest of
  // expect_at_rest holds.
  EXPECT_EQ(r.out, 0);
  EXPECT_GT(r.min_fluid_z, 0.0);
  EXPECT_GT(r.fluid_x_lo, 0.0);
  EXPECT_LT(r.fluid_x_hi, 0.3);
  EXPECT_LT(r.max_profile_error, 0.03);
  EXPECT_LT(r.vmax_end, 0.02 * r.celerity);
  EXPECT_LT(r.ke_end, 1e-5 * r.potential_scale);
  EXPECT_LE(r.gap_dp, 0.6);
  EXPECT_EQ(r.wall_contacts, 0);
  std::printf("mDBC no-slip-viscous tank 3D: bed row %.4f, first wall layer %.4f (issue 6 target 0.01: %s)\n",
              r.bed_pressure_error, r.wall_pressure_error,
              r.bed_pressure_error <= 0.01 && r.wall_pressure_error <= 0.01 ? "met" : "not met");
  EXPECT_LE(r.bed_pressure_error, 0.0145);
  EXPECT_LE(r.wall_pressure_error, 0.0145);
}
// Marrone ghosts (issue 6): the wall particles carry the fluid's pressure continued across the
// wall by rho g (z_node - z_b), with no repulsion: the lowest fluid layer rests at the wall
// surface's half-spacing (one run, one test: ctest starts each test in its own process).
//
// Issue 6's 1 % for the bed row's and the first wall layer's pressure against rho g (H - z):
// measured (dp 0.02 m, 2 s, CPU) 0.89 % and 0.89 %, interior profile 0.69 %, with the free-slip
// inviscid velocity; with the wall's velocity (the default since session 24) 0.77 % and 0.78 %
// (validation/results/cpu-2026-12-18/hydrostatic_compressed_start.md). From the lattice
// start (physics.initial_density = "hydrostatic") they were 1.40 %, 1.38 % and 1.16 %: the
// error was the fluid's, not the wall's. A lattice of spacing dp with the hydrostatic density
// gives each particle a volume m / rho smaller than its spacing, and the force pass then needs
// a pressure gradient steeper than rho g by about 3 (rho - rho0) / rho0 to carry the weight
// (+0.37 % of rho g H at the bed here, measured -0.5 %). What is left is the fluid's: the
// lattice's kernel gradient moment (0.9922 at h = sqrt(2) dp, a gradient 0.78 % steep) and its
// compressibility (+0.125 %); a closed box without a free surface has the same gradient
// (validation/results/cpu-2026-12-21/tank_gradient_moment.md).
TEST(Hydrostatic, Tank2DWithGhost) {
  const Result r = run_tank("hydrostatic2d.toml", 0.5, 0.0, 1.0, {"physics.boundary=ghost"});
  expect_at_rest(r, 1.0);
  EXPECT_LE(r.gap_dp, 0.6);
  EXPECT_EQ(r.wall_contacts, 0);
  EXPECT_LE(r.bed_pressure_error, 0.01);
  EXPECT_LE(r.wall_pressure_error, 0.01);
}

}  // namespace
}  // namespace breach
