// camera.h: a perspective camera framed on the model's world bounding sphere. Untilted it looks down −Z at
// the sphere's centre with +Y up, so a glTF asset's front (+Z) faces the viewer and its top (+Y) is up; the
// tilt turns the scene first (the camera angle, trackball/camera_angle.h, or the gimbal view). The
// same sphere, projected, is the trackball's ball (a drag on the model's silhouette grabs its surface).
// The camera frames the 3D viewport, the rectangle of the window the panels leave (view_layout.h).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "mesh/mesh_data.h"
#include "ui/view_layout.h"

namespace qv {

struct CameraState {
  float fov_y_deg = 35.0f;
  float zoom = 1.0f;     // > 1 moves closer; the wheel multiplies it by 1.1 per click
  glm::vec2 pan{0.0f};   // target offset in view-plane units of the sphere's radius
  float margin = 1.08f;  // the framed sphere fills 1/margin of the viewport's shorter side
  // The scene turned about the target before the camera sees it (unit): identity for the front view; the
  // gimbal view looks from above and to the side so that no ring of the zero pose is seen edge-on.
  glm::quat tilt{1.0f, 0.0f, 0.0f, 0.0f};
  // -1: the framing above; otherwise the model file's camera of this index (file_camera.h), if placed.
  int file_camera = -1;
};

struct CameraView {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 eye{0.0f, 0.0f, 1.0f};  // world units (the tilt undone)
  glm::vec3 target{0.0f};
  glm::vec2 ball_center_px{0.0f};  // window units, origin top-left (of the window, not the viewport)
  float ball_radius_px = 1.0f;     // the bounding sphere's projected radius, window units
};

// viewport in window units (the ball is in input units); the aspect is the viewport's. An empty viewport
// (a minimised window) gives a valid 1x1 camera rather than NaN.
CameraView frame_camera(const Bounds& bounds, const CameraState& state, const ScreenRect& viewport);
// The whole window as the viewport.
inline CameraView frame_camera(const Bounds& bounds, const CameraState& state, glm::ivec2 window_size) {
  return frame_camera(bounds, state,
                      ScreenRect{0.0f, 0.0f, static_cast<float>(window_size.x), static_cast<float>(window_size.y)});
}

// Keeps zoom within [0.05, 50] so the camera neither enters the model's centre nor vanishes.
float clamp_zoom(float zoom);

}  // namespace qv
