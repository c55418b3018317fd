// camera_angle.h: where the viewer's camera looks from. three_quarter (the default): from 20° above and 30°
// to the right of the front, so a model facing +Z (glTF's front) shows its front, right side and top at
// once — head on, an aircraft reads as a cross; straight_on: along −Z, a face exactly. The camera turns,
// not the model, so the identity stays the identity; the trackball's camera-space axes turn with it
// (Trackball::set_camera_rotation takes the tilt's conjugate).
#pragma once

#include <optional>
#include <string_view>

#include <glm/gtc/quaternion.hpp>

namespace qv {

enum class CameraAngle { three_quarter, straight_on };

// The scene's turn about the view's target before the camera sees it (viewer/camera.h's CameraState::tilt,
// unit): R_x(20°)·R_y(−30°) for three_quarter, the identity for straight_on.
glm::quat camera_angle_tilt(CameraAngle angle);

const char* name_of(CameraAngle angle);  // "three-quarter", "straight-on"
std::optional<CameraAngle> parse_camera_angle(std::string_view name);

}  // namespace qv
