// viewer.h: the viewer's state and its two entry points, shared by the window and the headless commands:
// handle(event) turns input into trackball, camera and model actions; frame() advances time and draws
// into whatever framebuffer is bound. Only the host differs between `quatview` and `quatview render`.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "app/camera.h"
#include "app/key_bindings.h"
#include "app/model_loader.h"
#include "gltf/load_model.h"
#include "platform/input_event.h"
#include "render/gpu_mesh.h"
#include "render/line_renderer.h"
#include "render/mesh_renderer.h"
#include "trackball/trackball.h"

namespace qv {

// The rotation about an arbitrary axis through a point, done by the vertex shader's second stage.
struct AxisDemoSettings {
  bool enabled = false;
  glm::vec3 point{0.0f};              // world units; set to the model centre when a model opens
  glm::vec3 direction{0.0f, 1.0f, 0.0f};
  float angle_deg = 0.0f;
  bool animate = false;
  float speed_deg_s = 45.0f;
  bool draw_axis = true;
};

struct ViewerSettings {
  bool show_overlay = true;       // ball silhouette, Bell's seam, drag arc, constraint axis
  bool show_panels = true;
  bool show_help = false;
  bool orbit_camera = false;      // false: the trackball rotates the object; true: the camera orbits it
  bool ball_follows_model = true; // the ball is the model's projected bounding sphere
  glm::vec3 background{0.13f, 0.14f, 0.16f};
  AxisDemoSettings axis_demo;
};

// Requests the host carries out after a frame (files, window state).
struct HostRequests {
  bool quit = false;
  bool screenshot = false;
  bool screenshot_with_panels = true;
  bool toggle_recording = false;
};

class Viewer {
 public:
  Viewer();
  ~Viewer();

  // Needs the GL context current. Compiles the shaders.
  bool init_gl(std::string* error);
  // Releases GL objects; call before the context goes away.
  void shutdown_gl();

  // --- Model ---
  // Synchronous (headless); on failure the current model stays and the error is returned.
  bool open_model_now(const std::string& path, std::string* error);
  // Asynchronous (window): frame() picks the result up; the current model stays until it arrives.
  void open_model(const std::string& path);
  void set_model(MeshData mesh, const std::string& path, std::vector<std::string> warnings = {},
                 ModelSummary summary = {});
  bool has_model() const { return !gpu_mesh_.empty(); }
  const std::string& model_path() const { return model_path_; }
  const Bounds& model_bounds() const { return bounds_; }
  const ModelSummary& model_summary() const { return summary_; }
  const std::vector<std::string>& model_warnings() const { return warnings_; }
  const std::string& status() const { return status_; }  // last error or notice, for the UI
  void set_status(const std::string& text) { status_ = text; }
  bool loading() const { return loader_.busy(); }
  float loading_progress() const { return loader_.progress(); }

  // --- Input and time ---
  // window_size in window units. ui_captured_mouse/keyboard: Dear ImGui wants this event.
  void handle(const InputEvent& event, bool ui_captured_mouse = false, bool ui_captured_keyboard = false);
  void perform(ViewerAction action, double t_s);
  // Advances animation to t_s and draws into the bound framebuffer of framebuffer_size pixels.
  void frame(double t_s, glm::ivec2 window_size, glm::ivec2 framebuffer_size);
  // True while something moves (drag, spin, snap, animation, loading): the host must keep drawing.
  bool animating() const;
  // Set by handle()/open; cleared by frame(): the picture is stale.
  bool needs_redraw() const { return dirty_ || animating(); }
  void mark_dirty() { dirty_ = true; }
  HostRequests take_requests();

  // --- State the panels read and edit ---
  Trackball& trackball() { return trackball_; }
  const Trackball& trackball() const { return trackball_; }
  ViewerSettings& settings() { return settings_; }
  CameraState& camera_state() { return camera_state_; }
  const CameraView& camera_view() const { return camera_view_; }
  glm::vec3 pivot() const { return pivot_; }
  // Line segments the panels add in world space for this frame (gimbal rings, ghost axes); cleared each frame.
  LineBatch& world_lines() { return world_lines_; }
  // The model drawn again with these orientations (ghost copies: the interpolation comparison).
  std::vector<glm::quat>& ghost_orientations() { return ghosts_; }
  glm::quat axis_demo_rotation() const;
  // Frames the camera for window_size and fits the ball to the model, as frame() does, then (manage =
  // false) leaves the ball alone: an event script replayed headless owns its geometry from here on.
  void fit_trackball(glm::ivec2 window_size, bool keep_managing);

 private:
  void apply_model_result(LoadResult result, const std::string& path);
  void update_trackball_geometry(glm::ivec2 window_size);
  void draw_overlay(glm::ivec2 window_size);
  void set_view(const glm::quat& orientation);
  void begin_pan(glm::vec2 px);

  Trackball trackball_;
  ViewerSettings settings_;
  CameraState camera_state_;
  CameraView camera_view_;
  glm::ivec2 window_size_{0};
  MeshRenderer mesh_renderer_;
  LineRenderer line_renderer_;
  GpuMesh gpu_mesh_;
  ModelLoader loader_;
  LineBatch world_lines_;
  LineBatch screen_lines_;
  std::vector<glm::quat> ghosts_;

  std::string model_path_;
  Bounds bounds_;
  ModelSummary summary_;
  std::vector<std::string> warnings_;
  std::string status_;
  glm::vec3 pivot_{0.0f};

  bool manage_ball_ = true;
  bool gl_ready_ = false;
  bool dirty_ = true;
  bool panning_ = false;
  glm::vec2 pan_start_px_{0.0f};
  glm::vec2 pan_start_{0.0f};
  double last_time_s_ = 0.0;
  double axis_demo_last_s_ = -1.0;
  HostRequests requests_;
};

}  // namespace qv
