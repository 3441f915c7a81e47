#include "core/motion/imposed_motion.h"

#include <algorithm>
#include <stdexcept>

namespace breach {

ImposedMotion::ImposedMotion(std::vector<BodySpec> bodies) : bodies_(std::move(bodies)) {
  if (bodies_.size() > static_cast<std::size_t>(kMaxBodies))
    throw std::runtime_error("at most " + std::to_string(kMaxBodies) + " moving bodies are supported");
}

Vec3d ImposedMotion::displacement(int b, double t) const {
  Vec3d d{0, 0, 0};
  for (const auto& s : bodies_.at(b).motion) {
    const double overlap = std::max(0.0, std::min(t, s.stop) - s.start);
    for (int a = 0; a < 3; ++a) d[a] += s.velocity[a] * overlap;
  }
  return d;
}

Vec3d ImposedMotion::velocity(int b, double t) const {
  for (const auto& s : bodies_.at(b).motion)
    if (t >= s.start && t < s.stop) return s.velocity;
  return {0, 0, 0};
}

BodyKinematics ImposedMotion::over_step(double t, double dt) const {
  BodyKinematics k;
  k.n = size();
  for (int b = 0; b < k.n; ++b) {
    const Vec3d d0 = displacement(b, t), d1 = displacement(b, t + dt);
    k.delta[b] = Vec3{real(d1[0] - d0[0]), real(d1[1] - d0[1]), real(d1[2] - d0[2])};
    k.velocity[b] = Vec3{real((d1[0] - d0[0]) / dt), real((d1[1] - d0[1]) / dt), real((d1[2] - d0[2]) / dt)};
  }
  return k;
}

}  // namespace breach
