#include "lessons/euler_demo.h"

#include <cmath>

namespace qv {

glm::dvec3 euler_demo_angles_deg(const EulerDemo& demo, double t) {
  return (1.0 - t) * demo.from_deg + t * demo.to_deg;
}

glm::dquat euler_demo_orientation(const EulerDemo& demo, const GimbalPreset& preset, double t) {
  return euler_degrees_to_quat(letters_from_named(preset, euler_demo_angles_deg(demo, t)), preset.convention);
}

bool advance_euler_demo(EulerDemo& demo, double dt_s) {
  if (!(demo.speed_per_s > 0.0) || !std::isfinite(demo.speed_per_s)) return false;
  demo.player.duration_s = 1.0 / demo.speed_per_s;
  return advance(demo.player, dt_s);
}

}  // namespace qv
