// Stability suite (ctest label `stability`, CPU, CI-affordable): hard cases must stay
// numerically stable. Each case runs with Verlet and with Symplectic, with DBC walls, and
// with mDBC and ghost walls where they hold (the others are listed, disabled, below with what
// goes wrong); each asserts: the run
// completes (no NaN or Inf: the watchdog would stop it), fluid density within +-20 % of rho0
// at every observation, no fluid particle through a wall (fluid stays inside the wall
// surfaces), kinetic energy bounded by the initial potential energy of the fluid.
// The rheology cases (a Carbopol block whose yield stress holds it, the stiff bi-viscosity
// and Papanastasiou limits) run on cases/block2d_carbopol.toml with DBC, mDBC and ghost walls
// (Marrone).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "core/scene/geometry.h"
#include "core/solver/engine_base.h"
#include "core/solver/setup.h"
#include "tests/support/run_helpers.h"

namespace breach {
namespace {

struct StabilityCase {
  std::string name, file;
  std::vector<std::string> sets;
  double x_lo, x_hi, z_lo;  // wall surfaces the fluid must stay within (m)
  double column_height;     // for the potential-energy bound (m)
  double z_hi = 1e9;        // a lid's surface, if the tank has one (m)
};

std::ostream& operator<<(std::ostream& os, const StabilityCase& c) { return os << c.name; }

class Stability : public ::testing::TestWithParam<std::tuple<StabilityCase, std::string, std::string>> {};

// coarse_dp10mm with mDBC walls and Symplectic was skipped as known to fail until session 9:
// at 0.238 s a wall particle under the thin front's tip took 1265 kg/m^3 from an
// ill-conditioned ghost-node extrapolation (the node sees the film from above only; its
// determinant passed the 1e-3 test), and its pressure kicked the tip up at 8.9 m/s, four
// particles out through the open top. The condition-number fallback to Shepard
// (physics.corrected_condition_max, core/physics/small_solve.h) cured it: maximum speed
// 1.65 m/s, density >= 994 kg/m^3, none out (validation/results/mdbc_condition.md).
TEST_P(Stability, StaysBounded) {
  const auto& [c, integrator, boundary] = GetParam();
  std::vector<std::string> sets = c.sets;
  sets.push_back("physics.integrator=" + integrator);
  sets.push_back("physics.boundary=" + boundary);
  sets.push_back("output.snapshot_interval=0");
  sets.push_back("run.density_band=0.2");
  const Scene scene = read_scene(testing::case_path(c.file), sets);
  RunOptions opt;
  opt.out_dir = testing::temp_dir(c.name + "_" + integrator + "_" + boundary);
  opt.backend = "cpu";
  opt.quiet = true;
  double max_dev = 0, max_ke = 0, pe = 0, min_z = 1e9, max_z = -1e9, min_x = 1e9, max_x = -1e9;
  const RunResult r = run_scene(scene, opt, testing::probes_and([&](EngineBase& e, const SolverSetup& s) {
    const HostSnapshot snap = e.snapshot();
    std::size_t nf = 0;
    for (std::size_t i = 0; i < snap.size(); ++i) {
      if (snap.code[i] != kFluid) continue;
      ++nf;
      const auto& p = snap.position[i];
      max_dev = std::max(max_dev, std::abs(double(snap.velocity_density[i].w) / s.rho0 - 1));
      min_z = std::min(min_z, double(p.z));
      max_z = std::max(max_z, double(p.z));
      min_x = std::min(min_x, double(p.x));
      max_x = std::max(max_x, double(p.x));
    }
    max_ke = std::max(max_ke, testing::kinetic_energy(snap, s.mass_fluid));
    pe = double(nf) * s.mass_fluid * std::abs(s.gravity[2]) * c.column_height;
  }));
  std::printf("%s/%s/%s: %ld steps, max |rho/rho0 - 1| %.4f, fluid x in [%.4f, %.4f], z in [%.4f, %.4f], max KE %.3g J "
              "(M g H %.3g J), out %lld\n",
              c.name.c_str(), integrator.c_str(), boundary.c_str(), r.steps, max_dev, min_x, max_x, min_z, max_z, max_ke, pe,
              static_cast<long long>(r.particles_out));
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_LT(max_dev, 0.2);
  EXPECT_GT(min_z, c.z_lo);
  EXPECT_LT(max_z, c.z_hi);
  EXPECT_GT(min_x, c.x_lo);
  EXPECT_LT(max_x, c.x_hi);
  EXPECT_EQ(r.particles_out, 0);
  EXPECT_LT(max_ke, pe);
}

const StabilityCase kCases[] = {
    // A gate rising at 2 m/s (12 x the experiment's), 2D.
    {"fast_gate", "gate2d_water.toml",
     {"run.dp=0.008", "run.t_end=0.4", "domain.max=[1.55,0,1.2]", "body.0.motion.0.velocity=[0,0,2]",
      "body.0.motion.0.stop=0.4"},
     0.0, 1.5, 0.0, 0.152},
    // The gate starting in contact with the fluid (its first layer 0.6 dp from the column).
    {"gate_in_contact", "gate2d_water.toml",
     {"run.dp=0.008", "run.t_end=0.4", "wall.1.min=[0.2928,0,0]", "wall.1.max=[0.3168,0,0.3]"},
     0.0, 1.5, 0.0, 0.152},
    // Coarse resolution: dp = 10 mm on the 2D gate scene (15 particles over the depth).
    {"coarse_dp10mm", "gate2d_water.toml", {"run.dp=0.01", "run.t_end=0.6"}, 0.0, 1.5, 0.0, 0.152},
    // A long rest: the 2D hydrostatic tank for 20 s of simulated time.
    {"long_rest_20s", "hydrostatic2d.toml", {"run.dp=0.05", "run.t_end=20", "output.probe_interval=0.1", "wall.0.layers=2"}, 0.0, 1.0,
     0.0, 0.5},
    // Fluid hitting corners: the Koshizuka-Oka column runs into the far wall and its corner,
    // in a closed 4 x 3 m tank, so that the run-up jet also hits the lid and its corners.
    // (In the case's open tank the jet rises along the far wall to 5.3 m with mDBC walls and
    // past 9 m with ghosts, since they hold it 0.5 dp from the wall where DBC's repulsion
    // keeps it about h off and slows it: a few of its particles fell outside the tank over
    // 3, 6 and 8 m walls, a splash rather than a wall failing.)
    {"corner_impact", "dambreak2d_koshizuka.toml",
     {"run.dp=0.04", "run.t_end=1.6", "wall.0.layers=2", "wall.0.open_faces=[]"}, 0.0, 4.0, 0.0, 2.0, 3.0},
};

INSTANTIATE_TEST_SUITE_P(Cases, Stability,
                         ::testing::Combine(::testing::ValuesIn(kCases), ::testing::Values("verlet", "symplectic"),
                                            ::testing::Values("dbc")),
                         [](const auto& info) {
                           return std::get<0>(info.param).name + "_" + std::get<1>(info.param) + "_" +
                                  std::get<2>(info.param);
                         });

// The same cases with mDBC and ghost walls (issue 4: "each boundary module as they land"),
// with their defaults: the no-penetration clamp (physics.wall_contact = "clamp",
// boundaries/contact/wall_contact.h) and, with Verlet, the Robert-Asselin filter
// (physics.verlet_filter = 0.1). All hold, with both integrators.
// Without the filter (DualSPHysics' Verlet, session 5) five Verlet cases were stopped by the
// density watchdog with fluid stretched below 0.8 rho0: gate_in_contact mDBC at 0.040 s and
// ghost at 0.033 s (next to the gate's lower edge as it lifts off the bed), coarse_dp10mm
// mDBC at 0.44 s, corner_impact mDBC at 0.44 s and ghost at 1.04 s. Each held with
// density_diffusion = "none", or with an Euler step every 10 or 20 steps instead of 40: the
// density diffusion, which these walls let act next to them, fed the leapfrog's two-level
// mode between Euler steps. VerletFilter below keeps one of them as a regression check.
// Before the clamp (session 4) mDBC and ghost walls let thin fast jets in through the bed,
// 3.5 and 4.9 dp on coarse_dp10mm, and mDBC lost 14 particles through the bed in
// corner_impact.
std::string case_name(const ::testing::TestParamInfo<std::tuple<StabilityCase, std::string, std::string>>& info) {
  return std::get<0>(info.param).name + "_" + std::get<1>(info.param) + "_" + std::get<2>(info.param);
}
INSTANTIATE_TEST_SUITE_P(Modules, Stability,
                         ::testing::Combine(::testing::ValuesIn(kCases), ::testing::Values("verlet", "symplectic"),
                                            ::testing::Values("mdbc", "ghost")),
                         case_name);

// The filter is what holds the Verlet cases: without it (verlet_filter = 0, DualSPHysics'
// scheme) the gate starting in contact with mDBC walls is stopped by the density watchdog
// (tension) within 0.1 s; with the default it runs to its end.
TEST(VerletFilter, HoldsTheGateInContactWithMdbcWalls) {
  auto run_with = [](const char* filter) {
    std::vector<std::string> sets = {"run.dp=0.008", "run.t_end=0.1", "wall.1.min=[0.2928,0,0]",
                                     "wall.1.max=[0.3168,0,0.3]", "physics.integrator=verlet",
                                     "physics.boundary=mdbc", "output.snapshot_interval=0", "run.density_band=0.2"};
    if (filter) sets.push_back(std::string("physics.verlet_filter=") + filter);
    RunOptions opt;
    opt.out_dir = testing::temp_dir(std::string("verlet_filter_") + (filter ? filter : "default"));
    opt.backend = "cpu";
    opt.quiet = true;
    return run_scene(read_scene(testing::case_path("gate2d_water.toml"), sets), opt);
  };
  const RunResult without = run_with("0");
  EXPECT_FALSE(without.completed) << "DualSPHysics' Verlet held this case: is the filter still needed?";
  EXPECT_NE(without.error.find("tension"), std::string::npos) << without.error;
  // and its diagnostic names the filter as the first thing to try
  EXPECT_NE(without.error.find("try physics.verlet_filter = 0.1"), std::string::npos) << without.error;
  const RunResult with = run_with(nullptr);
  EXPECT_TRUE(with.completed) << with.error;
}

// physics.wall_tension = "none": the coarse 2D gate (dp = 10 mm) with ghost walls, whose jet
// under the gate went 4.9 dp into the bed with the default "allow", stays within 0.2 dp of
// the bed's surface (measured 0.04-0.1 dp), density band 0.3 (the default).
TEST(WallTension, NoneKeepsTheCoarseGateJetOutOfTheBed) {
  const Scene scene = read_scene(testing::case_path("gate2d_water.toml"),
                                 {"run.dp=0.01", "run.t_end=0.6", "output.snapshot_interval=0",
                                  "physics.boundary=ghost", "physics.wall_tension=none"});
  RunOptions opt;
  opt.out_dir = testing::temp_dir("wall_tension_none_ghost");
  opt.backend = "cpu";
  opt.quiet = true;
  double min_z = 1e9;
  const RunResult r = run_scene(scene, opt, testing::probes_and([&](EngineBase& e, const SolverSetup&) {
    const HostSnapshot snap = e.snapshot();
    for (std::size_t i = 0; i < snap.size(); ++i)
      if (snap.code[i] == kFluid) min_z = std::min(min_z, double(snap.position[i].z));
  }));
  ASSERT_TRUE(r.completed) << r.error;
  std::printf("coarse gate, ghost, wall_tension none: lowest fluid z %.5f m (%.3f dp)\n", min_z, min_z / 0.01);
  EXPECT_GT(min_z, -0.2 * 0.01);
}

// --- Rheology: a gel block on a tray (cases/block2d_carbopol.toml), 0.1 s ---------------
// The law's table replaces the case's [[material]] (a --set cannot remove the yield stress
// of one law to give another law its keys). eta_max = 2000 Pa s: a held block creeps at
// about 250 Pa / 2000 Pa s = 0.125 1/s, 0.6 mm of height in 0.1 s, under one dp (5 mm); the
// unstable settings showed within 0.04 s (Verlet's leapfrog blew up; a step 5x longer left
// the block at a mean speed of 6 mm/s).
// The viscous step is 0.2 h^2 / nu_max (physics.viscous_dt_relaxation = 1, the default):
// with DualSPHysics' 0.2 (a step 5x longer) the held block never comes to rest.
struct RheologyCase {
  std::string name;
  std::string material;  // the [[material]] table's law lines
  bool holds;            // the yield stress holds the block: height change < 1 dp
};

std::ostream& operator<<(std::ostream& os, const RheologyCase& c) { return os << c.name; }

std::string block_scene_with(const RheologyCase& c, const std::string& dir) {
  std::ifstream in(testing::case_path("block2d_carbopol.toml"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto a = text.find("rheology = ");
  const auto b = text.find("[[wall]]");
  text = text.substr(0, a) + c.material + "\n\n" + text.substr(b);
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/block.toml";
  std::ofstream(file) << text;
  return file;
}

double peak_fluid_speed_of_the_tiny_b_block(const char* filter) {
  const RheologyCase c{"tiny_b", "rheology = \"bi-viscosity\"\ntau_c = 57.12\nB = 1.0e-4\nK = 15.35\nn = 0.42", false};
  const std::string dir = testing::temp_dir(std::string("tiny_b_verlet_dbc_") + (filter ? filter : "default"));
  std::vector<std::string> sets = {"physics.integrator=verlet", "physics.boundary=dbc", "run.t_end=0.1",
                                   "output.snapshot_interval=0", "output.probe_interval=0.005", "run.density_band=0.2"};
  if (filter) sets.push_back(std::string("physics.verlet_filter=") + filter);
  const Scene scene = read_scene(block_scene_with(c, dir + "_scene"), sets);
  RunOptions opt;
  opt.out_dir = dir;
  opt.backend = "cpu";
  opt.quiet = true;
  double peak = 0;
  const RunResult r = run_scene(scene, opt, testing::probes_and([&](EngineBase& e, const SolverSetup&) {
    const HostSnapshot snap = e.snapshot();
    for (std::size_t i = 0; i < snap.size(); ++i) {
      if (snap.code[i] != kFluid) continue;
      const auto& v = snap.velocity_density[i];
      peak = std::max(peak, std::sqrt(double(v.x) * v.x + double(v.z) * v.z));
    }
  }));
  EXPECT_TRUE(r.completed) << r.error;
  return peak;
}

// A non-Newtonian law feeds the same mode behind DBC walls (session 26): the bi-viscosity
// block with a tiny B (a 15 Pa s liquid, RheologyStability below) under DualSPHysics' Verlet
// (verlet_filter = 0) kicks particles to 1-5 m/s while it slumps at about 0.2 m/s, and with
// the series' rounding of Fourtakas' term one went through the bed. The default for a
// non-Newtonian scene is the filter; then the peak is the slump's own speed (0.19 m/s).
TEST(VerletFilter, KeepsAViscousGelBehindDbcWallsFromKicking) {
  const double without = peak_fluid_speed_of_the_tiny_b_block("0");
  const double with = peak_fluid_speed_of_the_tiny_b_block(nullptr);
  std::printf("tiny-B bi-viscosity block, Verlet, DBC: peak fluid speed %.3f m/s without the filter, %.3f with\n",
              without, with);
  EXPECT_GT(without, 1.0) << "DualSPHysics' Verlet held this case: is the filter still needed here?";
  EXPECT_LT(with, 0.5);
}

class RheologyStability
    : public ::testing::TestWithParam<std::tuple<RheologyCase, std::string, std::string>> {};

TEST_P(RheologyStability, StaysBoundedAndHoldsOrSlumps) {
  const auto& [c, integrator, boundary] = GetParam();
  const std::string dir = testing::temp_dir(c.name + "_" + integrator + "_" + boundary);
  const Scene scene = read_scene(block_scene_with(c, dir + "_scene"),
                                 {"physics.integrator=" + integrator, "physics.boundary=" + boundary,
                                  "run.t_end=0.1", "output.snapshot_interval=0", "output.probe_interval=0.05",
                                  "run.density_band=0.2"});
  RunOptions opt;
  opt.out_dir = dir;
  opt.backend = "cpu";
  opt.quiet = true;
  double max_dev = 0, top0 = -1, top = 0, min_z = 1e9, vmax_end = 0;
  const RunResult r = run_scene(scene, opt, testing::probes_and([&](EngineBase& e, const SolverSetup& s) {
    const HostSnapshot snap = e.snapshot();
    top = -1e9;
    vmax_end = 0;
    for (std::size_t i = 0; i < snap.size(); ++i) {
      if (snap.code[i] != kFluid) continue;
      const auto& p = snap.position[i];
      const auto& v = snap.velocity_density[i];
      max_dev = std::max(max_dev, std::abs(double(v.w) / s.rho0 - 1));
      top = std::max(top, double(p.z));
      min_z = std::min(min_z, double(p.z));
      vmax_end = std::max(vmax_end, std::sqrt(double(v.x) * v.x + double(v.z) * v.z));
    }
    if (top0 < 0) top0 = top;
  }));
  const double dp = scene.run.dp;
  std::printf("%s/%s/%s: %ld steps, max |rho/rho0 - 1| %.4f, top %.4f -> %.4f m, min z %.4f, max speed at end %.4f m/s %s\n",
              c.name.c_str(), integrator.c_str(), boundary.c_str(), r.steps, max_dev, top0, top, min_z, vmax_end,
              r.error.c_str());
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_LT(max_dev, 0.2);
  EXPECT_GT(min_z, 0.0);  // no gel particle through the bed (its surface is z = 0)
  EXPECT_EQ(r.particles_out, 0);
  if (c.holds) {
    EXPECT_LT(top0 - top, dp) << "the yield stress should hold the block";
    EXPECT_LT(vmax_end, 0.02);
  } else {
    EXPECT_GT(top0 - top, 2 * dp) << "a block this weak should slump";
  }
}

const RheologyCase kRheologyCases[] = {
    {"hb_block_holds",
     "rheology = \"herschel-bulkley\"\ntau_y = 1000.0\nK = 15.35\nn = 0.42\neta_max = 2000.0", true},
    {"hb_carbopol_slumps",
     "rheology = \"herschel-bulkley\"\ntau_y = 57.12\nK = 15.35\nn = 0.42\neta_max = 2000.0", false},
    // Large Papanastasiou m (1e4 s: eta at rest m tau_y = 1e7 Pa s, capped at eta_max).
    {"hbp_large_m_holds",
     "rheology = \"herschel-bulkley-papanastasiou\"\ntau_y = 1000.0\nK = 15.35\nn = 0.42\nm = 1.0e4\neta_max = 2000.0",
     true},
    // The paper's bi-viscosity law with a tiny B (1e-4): eta = K (1 + B) up to a switch rate
    // of tau_c / (2 K B) = 18,600 1/s, so the gel is a 15 Pa s liquid and slumps.
    {"biviscosity_tiny_B_slumps", "rheology = \"bi-viscosity\"\ntau_c = 57.12\nB = 1.0e-4\nK = 15.35\nn = 0.42",
     false},
};

INSTANTIATE_TEST_SUITE_P(Gel, RheologyStability,
                         ::testing::Combine(::testing::ValuesIn(kRheologyCases), ::testing::Values("verlet", "symplectic"),
                                            ::testing::Values("dbc", "mdbc", "ghost")),
                         [](const auto& info) {
                           return std::get<0>(info.param).name + "_" + std::get<1>(info.param) + "_" +
                                  std::get<2>(info.param);
                         });


// The wall-contact clamp at the rising gate's lower edge (boundaries/contact/clamp.h): the 3D
// water gate behind mDBC and ghost walls, dp = 20 mm, 250 Symplectic steps from the start, a
// snapshot after every step. A fluid particle that moved further in a step than its velocity
// carries it (1.5 max(|v_n|, |v_n+1|) dt, plus 0.02 dp) was pushed by the clamp; each such
// push must be one the geometry calls for: at the step's start the particle lay within
// s_min (0.25 dp) of a wall surface, plus what its velocity carried it, and it ends no
// closer to the surfaces than s_min less 0.02 dp. The true distance is computed here from the
// scene's boxes: the channel's closed faces and the gate's box, risen 0.17 t. Against the
// plane through the edge with its diagonal normal (before session 31) the clamp pushed
// particles that lay 0.4 dp in front of the gate's face (session 30, at dp = 10 mm).
double gate_scene_distance(const Scene& sc, double t, const Real4& p) {
  const WallBlock& tank = sc.walls[0];
  const WallBlock& gate = sc.walls[1];
  const double x = p.x, y = p.y, z = p.z;
  double d = std::min({x - tank.shape.min[0], tank.shape.max[0] - x, y - tank.shape.min[1], tank.shape.max[1] - y,
                       z - tank.shape.min[2]});  // the open top is no surface
  const double lift = sc.bodies[0].motion[0].velocity[2] * t;
  const double lo[3] = {gate.shape.min[0], gate.shape.min[1], gate.shape.min[2] + lift};
  const double hi[3] = {gate.shape.max[0], gate.shape.max[1], gate.shape.max[2] + lift};
  const double q[3] = {x, y, z};
  double out2 = 0, in = 1e9;
  for (int a = 0; a < 3; ++a) {
    const double below = lo[a] - q[a], above = q[a] - hi[a];
    if (below > 0) out2 += below * below;
    if (above > 0) out2 += above * above;
    in = std::min(in, std::min(q[a] - lo[a], hi[a] - q[a]));
  }
  const double to_gate = out2 > 0 ? std::sqrt(out2) : -in;
  return std::min(d, to_gate);
}

TEST(WallContact, GateEdgePushesOnlyWhereTheGeometrySays) {
  const double dp = 0.02, s_min = 0.25 * dp, tol = 0.02 * dp;
  for (const char* module : {"mdbc", "ghost"}) {
    const Scene sc = read_scene(testing::case_path("gate3d_water.toml"),
                                {"run.dp=0.02", "output.snapshot_interval=0", std::string("physics.boundary=") + module});
    const ParticleSet ps = build_particles(sc);
    auto e = make_engine("cpu", make_setup(sc, ps), ps);
    HostSnapshot a = e->snapshot();
    long pushes = 0;
    double farthest_before = 0, closest_after = 1e9;
    for (int k = 0; k < 250; ++k) {
      e->step();
      HostSnapshot b = e->snapshot();
      const double dt = b.time - a.time;
      for (std::size_t i = 0; i < b.size(); ++i) {
        if (b.code[i] != kFluid) continue;
        const Real4 &x0 = a.position[i], &x1 = b.position[i];
        const Real4 &v0 = a.velocity_density[i], &v1 = b.velocity_density[i];
        const double moved = std::sqrt(double(x1.x - x0.x) * (x1.x - x0.x) + double(x1.y - x0.y) * (x1.y - x0.y) +
                                       double(x1.z - x0.z) * (x1.z - x0.z));
        const double carried = 1.5 * dt *
                               std::max(std::sqrt(double(v0.x) * v0.x + double(v0.y) * v0.y + double(v0.z) * v0.z),
                                        std::sqrt(double(v1.x) * v1.x + double(v1.y) * v1.y + double(v1.z) * v1.z));
        if (moved <= carried + tol) continue;
        ++pushes;
        const double before = gate_scene_distance(sc, a.time, x0) - carried;
        const double after = gate_scene_distance(sc, b.time, x1);
        farthest_before = std::max(farthest_before, before);
        closest_after = std::min(closest_after, after);
        EXPECT_LT(before, s_min + tol) << module << ": particle " << i << " at (" << x0.x << ", " << x0.y << ", "
                                       << x0.z << ") t = " << a.time << " pushed to (" << x1.x << ", " << x1.y << ", "
                                       << x1.z << ")";
        EXPECT_GT(after, s_min - tol) << module << ": particle " << i << " pushed to (" << x1.x << ", " << x1.y << ", "
                                      << x1.z << ") t = " << b.time;
      }
      a = std::move(b);
    }
    std::printf("%s: %ld pushes beyond the velocity's reach; before them at most %.3f dp from a wall (less the "
                "reach), after them at least %.3f dp; %lld wall contacts\n",
                module, pushes, farthest_before / dp, closest_after / dp, static_cast<long long>(e->wall_contacts()));
  }
}

}  // namespace
}  // namespace breach
