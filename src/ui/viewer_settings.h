// viewer_settings.h: the viewer's own options (beyond the trackball's), which the panels edit in place:
// what is drawn, how the trackball's rotation is applied, and the arbitrary-axis demo. World units are
// the model's (glTF metres); angles at this edge are in degrees and speeds in degrees per second.
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "trackball/camera_angle.h"

namespace qv {

// How the vertex shader gets the arbitrary-axis rotation: as a quaternion and a pivot (p + q (v - p) q*),
// or as the seven-step composite M multiplied out on the CPU and uploaded as a mat4.
enum class AxisShaderForm { quaternion, matrix };

// The rotation about an arbitrary axis through a point, done by the vertex shader's second stage
// (shaders/mesh.vert: u_axis_rotation about u_axis_pivot, or u_axis_matrix).
struct AxisDemoSettings {
  bool enabled = false;
  glm::vec3 point{0.0f};                  // world units; set to the model centre when a model opens
  glm::vec3 direction{0.0f, 1.0f, 0.0f};  // any non-zero length; a zero axis draws no rotation
  float angle_deg = 0.0f;
  bool animate = false;
  float speed_deg_s = 45.0f;
  bool draw_axis = true;
  bool pick_point = false;  // armed: the next left click on the model sets `point`
  AxisShaderForm shader_form = AxisShaderForm::quaternion;
};

// The Change of basis panel's point, when picked on the model: the viewer fills picked_world (world units,
// as drawn, the arbitrary-axis turn undone) and disarms; the panel takes the point and clears it.
struct BasisPickSettings {
  bool pick_point = false;  // armed: the next left click on the model picks the point
  std::optional<glm::vec3> picked_world;
};

// How materials are lit: glTF's metallic-roughness under a studio rig and environment fixed to the
// camera, or the flat teaching shading (base colour, one light, a hemisphere ambient).
enum class Shading { pbr, flat };

struct ViewerSettings {
  bool show_overlay = true;  // ball silhouette, Bell's seam, drag arc, constraint axis
  // While something moves the window draws lighter frames (viewer/frame_quality.h) and the full one when
  // it rests; off: every frame is the full one.
  bool interactive_frames = true;
  bool show_panels = true;
  bool show_help = false;
  bool dock_panels = true;    // panels stacked at the left and right edges; off: free, moved by hand
  bool orbit_camera = false;  // false: the trackball rotates the object; true: the camera orbits it
  // Where the camera looks from (trackball/camera_angle.h); the Viewer turns its camera by set_camera_angle().
  CameraAngle camera_angle = CameraAngle::three_quarter;
  bool ball_follows_model = true;  // the ball is the model's projected bounding sphere
  float content_scale = 1.0f;      // HiDPI, from the host: fonts and panel widths scale by it
  glm::vec3 background{0.13f, 0.14f, 0.16f};
  Shading shading = Shading::pbr;
  AxisDemoSettings axis_demo;
  BasisPickSettings basis_pick;
};

}  // namespace qv
