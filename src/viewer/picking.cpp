// The viewer's picking: a double-click (or an armed axis-demo or change-of-basis click) asks for the surface
// point under the cursor; the next draw reads its depth and turns it back into object coordinates (or,
// for the Change of basis panel, world coordinates as drawn).
#include <cmath>
#include <cstdio>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "render/read_depth.h"
#include "viewer/viewer.h"

namespace qv {

void Viewer::pick_at(glm::vec2 window_px, PickTarget target) {
  pick_pending_ = true;
  pick_target_ = target;
  pick_px_ = window_px;
  dirty_ = true;
}

void Viewer::resolve_pick(const PixelRect& view_px, glm::ivec2 window_size, glm::ivec2 framebuffer_size,
                          const glm::mat4& view_projection) {
  pick_pending_ = false;
  if (pick_target_ == PickTarget::axis_pivot) settings_.axis_demo.pick_point = false;
  if (pick_target_ == PickTarget::basis_point) settings_.basis_pick.pick_point = false;
  // Window units to framebuffer pixels (HiDPI: the framebuffer may have more pixels than the window).
  glm::vec2 scale = glm::vec2(framebuffer_size) / glm::max(glm::vec2(window_size), glm::vec2(1.0f));
  int x = static_cast<int>(std::floor(pick_px_.x * scale.x)), y = static_cast<int>(std::floor(pick_px_.y * scale.y));
  // Only the 3D viewport shows the model (y counted from the top here, from the bottom in view_px).
  const int gl_y = framebuffer_size.y - 1 - y;
  const bool in_view = x >= view_px.x && x < view_px.x + view_px.w && gl_y >= view_px.y && gl_y < view_px.y + view_px.h;
  std::optional<float> depth = in_view ? read_depth_at(x, y, framebuffer_size.x, framebuffer_size.y) : std::nullopt;
  if (!depth || hide_model_) {
    set_status("nothing picked: no model surface under the cursor");
    return;
  }
  glm::vec3 window_point(x + 0.5f, static_cast<float>(gl_y) + 0.5f, *depth);
  glm::vec3 drawn = glm::unProject(window_point, glm::mat4(1.0f), view_projection,
                                   glm::vec4(view_px.x, view_px.y, view_px.w, view_px.h));
  if (!std::isfinite(drawn.x) || !std::isfinite(drawn.y) || !std::isfinite(drawn.z)) {
    set_status("nothing picked: the depth did not give a point");
    return;
  }
  // Undo the shader's second stage (the axis demo), then, for the rotation centre, the trackball's turn.
  const AxisDemoSettings& demo = settings_.axis_demo;
  glm::vec3 before_axis = demo.point + glm::conjugate(axis_demo_rotation()) * (drawn - demo.point);
  char buf[96];
  if (pick_target_ == PickTarget::basis_point) {
    settings_.basis_pick.picked_world = before_axis;
    std::snprintf(buf, sizeof buf, "point at (%.3g, %.3g, %.3g)", before_axis.x, before_axis.y, before_axis.z);
  } else if (pick_target_ == PickTarget::axis_pivot) {
    settings_.axis_demo.point = before_axis;
    std::snprintf(buf, sizeof buf, "axis pivot at (%.3g, %.3g, %.3g)", before_axis.x, before_axis.y, before_axis.z);
  } else {
    // In orbit mode the view carries the trackball's turn, and only the model frame is left to undo.
    const glm::quat turn =
        settings_.orbit_camera ? model_frame_ : glm::normalize(trackball_.orientation() * model_frame_);
    glm::vec3 object = pivot_ + glm::conjugate(turn) * (before_axis - pivot_);
    // The new centre is a fixed point of the turn, so it is drawn at its object position; centring the
    // camera on it keeps the picked point under the view axis (the model slides, as in MeshLab).
    pivot_ = object;
    float radius = bounds_.radius > 0.0f ? bounds_.radius : 1.0f;
    camera_state_.pan = glm::vec2(object - bounds_.center) / radius;
    std::snprintf(buf, sizeof buf, "rotation centre at (%.3g, %.3g, %.3g)", object.x, object.y, object.z);
  }
  set_status(buf);
  dirty_ = true;
}

}  // namespace qv
