// Imposed motion: displacements integrate piecewise-constant velocities exactly, also when a
// segment starts or stops inside a step.
#include <gtest/gtest.h>

#include "core/motion/imposed_motion.h"

namespace breach {
namespace {

TEST(Motion, GateRisesAtConstantSpeedThenStops) {
  BodySpec gate;
  gate.name = "gate";
  gate.motion.push_back({0.1, 0.5, {0, 0, 0.17}});
  gate.motion.push_back({0.5, 0.6, {0.2, 0, 0}});
  const ImposedMotion m({gate});
  EXPECT_DOUBLE_EQ(m.displacement(0, 0.05)[2], 0.0);
  EXPECT_NEAR(m.displacement(0, 0.3)[2], 0.17 * 0.2, 1e-15);
  EXPECT_NEAR(m.displacement(0, 2.0)[2], 0.17 * 0.4, 1e-15);
  EXPECT_NEAR(m.displacement(0, 2.0)[0], 0.2 * 0.1, 1e-15);
  EXPECT_EQ(m.velocity(0, 0.2)[2], 0.17);
  EXPECT_EQ(m.velocity(0, 0.55)[2], 0.0);
  // A step across the start time moves by the overlap only.
  const BodyKinematics k = m.over_step(0.09, 0.02);
  EXPECT_NEAR(k.delta[0].z, 0.17 * 0.01, 1e-7);
  // Summing many steps reproduces the displacement.
  double z = 0, t = 0;
  const double dt = 1.3e-4;
  while (t < 0.7) {
    z += m.over_step(t, dt).delta[0].z;
    t += dt;
  }
  EXPECT_NEAR(z, m.displacement(0, t)[2], 1e-5);
}

}  // namespace
}  // namespace breach
