// Float32 positions with a rounding remainder (run.position_update = "compensated",
// core/time/integrators.h add_compensated). A viscous-limited run moves a particle by a few
// ulps of its coordinate per step; plain float additions then give every binade of x its own
// systematic speed error, which tore the sheared layers of the Carbopol channel apart
// (validation/results/poiseuille_shear_instability.md).
//  * add_compensated alone: 2 M increments of 4e-8 m onto x = 0.04 m (the channel at b/40)
//    land within an ulp of the exact sum; plain addition is off by several percent.
//  * A whole run: a 2D periodic box translating at 0.064 m/s with the channel's b/40 step
//    (6.25e-7 s) for 2000 steps. Its forces vanish (uniform velocity and density), so every
//    particle must move by exactly u t: compensated, within 1e-4 of that displacement;
//    plain, particles in different binades of x lag or lead by percent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/scene/geometry.h"
#include "core/scene/scene_reader.h"
#include "core/solver/engine_base.h"
#include "core/solver/setup.h"
#include "core/time/integrators.h"

namespace breach {
namespace {

TEST(CompensatedPositions, SumOfSmallIncrementsIsExact) {
  const int n = 2000000;
  const real d = real(4e-8);
  real plain = real(0.04), comp = real(0.04), carry = 0;
  for (int k = 0; k < n; ++k) {
    plain += d;
    add_compensated(comp, d, carry);
  }
  const double exact = double(real(0.04)) + double(n) * double(d);
  const double moved = exact - double(real(0.04));
  EXPECT_LT(std::fabs(double(comp) - exact), 1e-8) << "compensated sum off by " << double(comp) - exact << " m";
  EXPECT_GT(std::fabs(double(plain) - exact), 0.01 * moved)
      << "plain float sum off by only " << (double(plain) - exact) / moved * 100 << " % of the displacement";
}

// The largest error of the displacement over the box, as a fraction of u t.
double box_displacement_error(const std::string& update) {
  const std::string text = R"(
[domain]
dim = 2
min = [0, 0, -0.02]
max = [0.05, 0, 0.02]
periodic = ["x", "z"]

[run]
dp = 0.0025
t_end = 1.0
dt_fixed = 6.25e-7
position_update = ")" + update + R"("

[physics]
gravity = [0, 0, 0]
speed_of_sound = 1.5
initial_density = "uniform"

[[fluid]]
min = [0, 0, -0.02]
max = [0.05, 0, 0.02]

[output]
snapshot_interval = 0
)";
  const Scene scene = read_scene_string(text, "translating_box.toml");
  const ParticleSet ps = build_particles(scene);
  auto e = make_engine("cpu", make_setup(scene, ps), ps);
  EngineState st = e->save_state();
  const real u = real(0.064);
  for (auto& v : st.velocity_density) v.x = u;
  e->restore_state(st);
  std::vector<double> x0(st.position.size());
  for (std::size_t k = 0; k < st.position.size(); ++k) x0[st.id[k]] = st.position[k].x;
  const int steps = 2000;
  for (int k = 0; k < steps; ++k) e->step();
  const EngineState end = e->save_state();
  const double moved = double(u) * steps * 6.25e-7, period = 0.05;
  double worst = 0;
  for (std::size_t k = 0; k < end.position.size(); ++k) {
    double dx = double(end.position[k].x) - x0[end.id[k]];
    dx -= period * std::round((dx - moved) / period);  // unwrap the periodic axis
    worst = std::max(worst, std::fabs(dx - moved) / moved);
    EXPECT_EQ(end.velocity_density[k].x, u);  // no force acts: the test is the positions alone
  }
  return worst;
}

TEST(CompensatedPositions, TranslatingBoxMovesByExactlyUt) {
  const double comp = box_displacement_error("compensated"), plain = box_displacement_error("plain");
  std::printf("worst displacement error: compensated %.3g %%, plain %.3g %%\n", comp * 100, plain * 100);
  EXPECT_LT(comp, 1e-4) << "compensated: worst displacement error " << comp * 100 << " %";
  EXPECT_GT(plain, 100 * comp) << "plain: worst displacement error " << plain * 100 << " %";
}

}  // namespace
}  // namespace breach
