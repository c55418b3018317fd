#include "trackball/camera_angle.h"

namespace qv {

glm::quat camera_angle_tilt(CameraAngle angle) {
  if (angle == CameraAngle::straight_on) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  // First about the vertical (the camera goes 30° to the model's right), then about the view's horizontal
  // (20° up): the vertical stays vertical on screen, so upright models stand upright.
  return glm::normalize(glm::angleAxis(glm::radians(20.0f), glm::vec3(1.0f, 0.0f, 0.0f)) *
                        glm::angleAxis(glm::radians(-30.0f), glm::vec3(0.0f, 1.0f, 0.0f)));
}

const char* name_of(CameraAngle angle) { return angle == CameraAngle::straight_on ? "straight-on" : "three-quarter"; }

std::optional<CameraAngle> parse_camera_angle(std::string_view name) {
  if (name == "three-quarter") return CameraAngle::three_quarter;
  if (name == "straight-on") return CameraAngle::straight_on;
  return std::nullopt;
}

}  // namespace qv
