// scene_params.h: everything the 3D view's draw calls take, computed from the viewer's state by one pure
// function (no GL): sizes and the viewport in pixels, the frame's quality, the model's, ghosts' and rings'
// shader parameters (render/mesh_renderer.h), the line batches and their transforms. The scene's cache key
// is derived from this struct member by member (scene_key.h), so a parameter added here is in the key.
// Window units: origin top-left, y down; pixel rectangles: GL's origin (bottom-left).
#pragma once

#include <optional>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "lessons/world_segment.h"
#include "render/draw_region.h"
#include "render/line_renderer.h"
#include "render/mesh_renderer.h"
#include "ui/view_layout.h"
#include "ui/viewer_settings.h"
#include "viewer/camera.h"
#include "viewer/frame_quality.h"

namespace qv {

// Towards the light, in camera space: upper left, in front.
glm::vec3 light_from_camera();

// A ring drawn as the unit torus of its colour (the viewer keeps one mesh per colour).
struct RingDraw {
  glm::vec4 color{1.0f};
  MeshDrawParams params;
};

// A plain struct on purpose (no constructors, no arrays): the key visits its members (aggregate_fields.h).
struct SceneDrawParams {
  glm::ivec2 framebuffer_size{0};
  glm::ivec2 layer_size{0};  // the scene's layer: the framebuffer scaled by `scale`
  glm::ivec2 window_size{0};
  ScreenRect view;           // the 3D viewport, window units
  PixelRect view_px;         // the viewport in the layer's pixels
  PixelRect view_on_screen;  // the viewport in the framebuffer's pixels: what a changed scene repaints
  int lod_level = 0;         // frame_quality.h
  int samples = 0;
  float scale = 1.0f;             // clamped to [InteractiveQuality::kMinScale, 1]
  long long mesh_generation = 0;  // counts uploads and added levels
  glm::vec3 background{0.0f};
  bool draws_model = true;  // false: only the ghosts (the comparison strips replace the model)
  MeshDrawParams model;
  std::vector<MeshDrawParams> ghosts;
  std::vector<RingDraw> rings;
  LineBatch axis_lines;           // the arbitrary axis, in the model's frame: drawn with model.projection * model.view
  glm::mat4 world_to_clip{1.0f};  // the camera's, for the panels' world lines
  LineBatch world_lines;
  glm::mat4 overlay_to_clip{1.0f};  // window units over the viewport
  LineBatch overlay_lines;          // the trackball overlay (empty when it is off)
  float line_width_px = 2.0f;       // in the layer's pixels: lines keep their width when it is smaller
  float overlay_width_px = 1.5f;

  // A window of a pixel or two (or a viewport the panels squeezed to nothing) shows only the background.
  bool shows_scene() const { return view_px.w >= 2 && view_px.h >= 2 && window_size.x >= 2 && window_size.y >= 2; }
};

// What the picture depends on, gathered by the viewer (or a test) for one frame. The pointed-to lists
// must outlive the call; null is an empty list.
struct SceneState {
  glm::ivec2 framebuffer_size{0};
  glm::ivec2 window_size{0};
  ScreenRect viewport;   // window units, clipped to the window
  FrameQuality quality;  // the frame's (a pick draws FrameQuality{}: its depth is read at full size)
  long long mesh_generation = 0;
  bool hide_model = false;
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // the trackball's, unit
  glm::quat model_frame{1.0f, 0.0f, 0.0f, 0.0f};  // the axes the model is shown on, unit
  glm::vec3 pivot{0.0f};                          // the rotation centre, world units
  float model_radius = 1.0f;                      // the bounding sphere's, world units
  CameraView camera;
  glm::quat tilt{1.0f, 0.0f, 0.0f, 0.0f};           // CameraState::tilt
  std::optional<glm::quat> file_camera_rotation;    // the file camera looked through (its node's), or none
  glm::quat axis_rotation{1.0f, 0.0f, 0.0f, 0.0f};  // the arbitrary-axis turn (Viewer::axis_demo_rotation)
  const std::vector<GhostCopy>* ghosts = nullptr;
  const std::vector<SceneRing>* rings = nullptr;
  const LineBatch* world_lines = nullptr;
  const LineBatch* overlay_lines = nullptr;  // built from the trackball (overlay_lines.h) when shown
};

// Fills `out` (its lists keep their storage: a steady frame allocates nothing).
void compute_scene_params(const SceneState& state, const ViewerSettings& settings, SceneDrawParams& out);

// A rectangle in window units as framebuffer pixels of `framebuffer_size`, GL's origin, rounded outwards.
PixelRect framebuffer_rect(const ScreenRect& r, glm::ivec2 window_size, glm::ivec2 framebuffer_size);

}  // namespace qv
