// Stability suite (ctest label `stability`, CPU, CI-affordable): hard cases must stay
// numerically stable. Each case runs with Verlet and with Symplectic and asserts: the run
// completes (no NaN or Inf: the watchdog would stop it), fluid density within +-20 % of rho0
// at every observation, no fluid particle through a wall (fluid stays inside the wall
// surfaces), kinetic energy bounded by the initial potential energy of the fluid.
// Cases needing rheology (a Carbopol column at rest, stiff bi-viscosity and Papanastasiou
// limits) and the mDBC/ghost modules join when those land (issues 3 and 6).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/support/run_helpers.h"

namespace breach {
namespace {

struct StabilityCase {
  std::string name, file;
  std::vector<std::string> sets;
  double x_lo, x_hi, z_lo;  // wall surfaces the fluid must stay within (m)
  double column_height;     // for the potential-energy bound (m)
};

std::ostream& operator<<(std::ostream& os, const StabilityCase& c) { return os << c.name; }

class Stability : public ::testing::TestWithParam<std::tuple<StabilityCase, std::string>> {};

TEST_P(Stability, StaysBounded) {
  const auto& [c, integrator] = GetParam();
  std::vector<std::string> sets = c.sets;
  sets.push_back("physics.integrator=" + integrator);
  sets.push_back("output.snapshot_interval=0");
  sets.push_back("run.density_band=0.2");
  const Scene scene = read_scene(testing::case_path(c.file), sets);
  RunOptions opt;
  opt.out_dir = testing::temp_dir(c.name + "_" + integrator);
  opt.backend = "cpu";
  opt.quiet = true;
  double max_dev = 0, max_ke = 0, pe = 0, min_z = 1e9, min_x = 1e9, max_x = -1e9;
  const RunResult r = run_scene(scene, opt, testing::probes_and([&](EngineBase& e, const SolverSetup& s) {
    const HostSnapshot snap = e.snapshot();
    std::size_t nf = 0;
    for (std::size_t i = 0; i < snap.size(); ++i) {
      if (snap.code[i] != kFluid) continue;
      ++nf;
      const auto& p = snap.position[i];
      max_dev = std::max(max_dev, std::abs(double(snap.velocity_density[i].w) / s.rho0 - 1));
      min_z = std::min(min_z, double(p.z));
      min_x = std::min(min_x, double(p.x));
      max_x = std::max(max_x, double(p.x));
    }
    max_ke = std::max(max_ke, testing::kinetic_energy(snap, s.mass_fluid));
    pe = double(nf) * s.mass_fluid * std::abs(s.gravity[2]) * c.column_height;
  }));
  std::printf("%s/%s: %ld steps, max |rho/rho0 - 1| %.4f, fluid x in [%.4f, %.4f], min z %.4f, max KE %.3g J "
              "(M g H %.3g J), out %lld\n",
              c.name.c_str(), integrator.c_str(), r.steps, max_dev, min_x, max_x, min_z, max_ke, pe,
              static_cast<long long>(r.particles_out));
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_LT(max_dev, 0.2);
  EXPECT_GT(min_z, c.z_lo);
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
    // Fluid hitting corners: the Koshizuka-Oka column runs into the far wall and its corner
    // (the run-up jet rises above the 3 m walls: the domain reaches 8 m so none is lost).
    {"corner_impact", "dambreak2d_koshizuka.toml", {"run.dp=0.04", "run.t_end=1.6", "wall.0.layers=2", "domain.max=[4.1,0,8]"}, 0.0, 4.0, 0.0,
     2.0},
};

INSTANTIATE_TEST_SUITE_P(Cases, Stability,
                         ::testing::Combine(::testing::ValuesIn(kCases), ::testing::Values("verlet", "symplectic")),
                         [](const auto& info) {
                           return std::get<0>(info.param).name + "_" + std::get<1>(info.param);
                         });

}  // namespace
}  // namespace breach
