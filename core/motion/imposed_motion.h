// Breach: imposed motion of bodies (PHYSICS.md section 8): piecewise-constant velocity
// segments with start and stop times, e.g. the gate rising at 0.17 m/s. Displacements are
// integrated exactly over a step, so a segment that starts or stops inside a step moves the
// body by the right amount.
#pragma once

#include <vector>

#include "core/scene/scene.h"
#include "core/time/integrators.h"

namespace breach {

class ImposedMotion {
 public:
  ImposedMotion() = default;
  explicit ImposedMotion(std::vector<BodySpec> bodies);

  int size() const { return static_cast<int>(bodies_.size()); }
  // Displacement of body b from its initial position at time t, m.
  Vec3d displacement(int b, double t) const;
  // Velocity of body b at time t (the segment active at t), m/s.
  Vec3d velocity(int b, double t) const;
  // Displacements over [t, t + dt] and mean velocities, for the step kernels.
  BodyKinematics over_step(double t, double dt) const;

 private:
  std::vector<BodySpec> bodies_;
};

}  // namespace breach
