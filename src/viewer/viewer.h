// viewer.h: the viewer's state and its two entry points, shared by the window and the headless commands:
// handle(event) turns input into trackball, camera and model actions; frame() advances time and draws
// into whatever framebuffer is bound. Only the host differs between `quatview` and `quatview render`.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gltf/load_model.h"
#include "input/input_event.h"
#include "lab/drag_record.h"
#include "lessons/world_segment.h"
#include "render/draw_region.h"
#include "render/gpu_mesh.h"
#include "render/line_renderer.h"
#include "render/mesh_renderer.h"
#include "trackball/settings_fields.h"
#include "trackball/trackball.h"
#include "ui/panel_context.h"
#include "ui/panel_state.h"
#include "ui/viewer_settings.h"
#include "viewer/camera.h"
#include "viewer/double_click.h"
#include "viewer/frame_composition.h"
#include "viewer/frame_quality.h"
#include "viewer/key_bindings.h"
#include "viewer/lod_builder.h"
#include "viewer/model_loader.h"
#include "viewer/scene_params.h"
#include "viewer/typing_filter.h"
#include "viewer/viewer_command.h"

namespace qv {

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

  // Needs the GL context current. Compiles the shaders. The viewer then owns GL objects, freed when it
  // dies: destroy it before the context (hosts declare the context first).
  Expected<void> init_gl();

  // --- Model ---
  // Asynchronous (window): frame() picks the result up; the current model stays until it arrives.
  void open_model(const std::string& path);
  // Uploads the mesh when GL is ready (init_gl first); without GL (logic tests) only its bounds count.
  void set_model(MeshData mesh, const std::string& path, std::vector<std::string> warnings = {},
                 ModelSummary summary = {});
  bool has_model() const { return !model_path_.empty(); }
  const std::string& model_path() const { return model_path_; }
  const Bounds& model_bounds() const { return bounds_; }
  const ModelSummary& model_summary() const { return summary_; }
  // The file camera the view looks through (CameraState::file_camera), or nullptr for the framing.
  const CameraSummary* active_file_camera() const;
  const std::vector<std::string>& model_warnings() const { return warnings_; }
  // The last error or notice, for the status line. A notice expires kStatusLifetimeS after it was set
  // (advance() clears it) or is replaced when its fact changes; "loading ..." lasts while the load runs.
  static constexpr double kStatusLifetimeS = 5.0;
  const std::string& status() const { return status_; }
  void set_status(const std::string& text);
  // A short message on the view naming the state a toggle key just set ("surface: Bell's sheet"); it
  // lasts kFlashLifetimeS.
  static constexpr double kFlashLifetimeS = 1.5;
  const std::string& flash() const { return flash_; }
  // Whether any input (a press, a key, the wheel, a drop) arrived: the first screen shows "H: keys" until then.
  bool had_input() const { return had_input_; }
  // The state of what `action`'s key toggles or cycles, e.g. "incremental" for M ("" when it has none):
  // the help lists it beside each key and the status line is made of them.
  std::string action_state(ViewerAction action) const;
  // The modes in one line: "absolute · bell · single · spin 0.5 s · snap 10° · world" (UTF-8).
  std::string mode_line() const;
  bool loading() const { return loader_.busy(); }
  float loading_progress() const { return loader_.progress(); }

  // --- Input and time ---
  // The one entry for input, from the window and from a replayed event script alike. ui_captured_mouse /
  // keyboard: Dear ImGui took this event (the pointer is over a panel, a text field has the keyboard).
  // Keys act on what is under the pointer and a burst of typing is no mode keys (typing_filter.h): a
  // letter key acts kMaxGapS after it came, in handle() or advance().
  // Returns whether the event changed anything the picture shows.
  bool handle(const InputEvent& event, bool ui_captured_mouse = false, bool ui_captured_keyboard = false);
  void perform(ViewerAction action, double t_s);
  // The other entry: a panel's request as a typed command (viewer_command.h), from the window and from a
  // replayed script alike; it acts at once at t_s (viewer_commands.cpp).
  void run(const ViewerCommand& command, double t_s);
  // No more input follows (a replayed script's end): the letter keys still held act now, at t_s.
  void end_of_input(double t_s);
  // The window's size in window units (the host reports it in frame(); a replay by resize events).
  void set_window_size(glm::ivec2 window_size);
  glm::ivec2 window_size() const { return window_size_; }
  // The 3D viewport: the rectangle of the window the panels leave (window units, origin top-left). The
  // camera frames it, the trackball's ball sits in it, picking and the overlay use it, and the model is
  // drawn only inside it. The panels' hand-over sets it every frame (a script by its "view" lines); until
  // then, and after clear_viewport(), it is the whole window. Always clipped to the window.
  void set_viewport(const ScreenRect& viewport);
  void clear_viewport();
  ScreenRect viewport() const;
  // The scene turned before the camera sees it (camera.h; the gimbal view); the trackball's drags follow.
  void set_view_tilt(const glm::quat& tilt);
  glm::quat view_tilt() const { return camera_state_.tilt; }
  // The camera's angle (settings().camera_angle) and the tilt it gives; the panels' gimbal view overrides
  // the tilt while it shows.
  void set_camera_angle(CameraAngle angle);
  // The settings a "set" line names (settings_fields.h): the trackball's and the viewer's, as they are now;
  // take_setting_values() sets them all (values already checked).
  SettingValues setting_values() const;
  void take_setting_values(const SettingValues& values);
  // The camera for a viewport, as the next frame will frame it (labels placed before the frame is drawn).
  CameraView camera_for(const ScreenRect& viewport) const { return frame_camera(bounds_, camera_state_, viewport); }
  // Advances time to t_s (loading, camera, ball, spin, snap, animations, status expiry) without drawing.
  void advance(double t_s);
  // Draws the state at the last advance() into the bound framebuffer of framebuffer_size pixels: the draw
  // parameters computed (scene_params.h), the scene into its layer at the frame's quality unless its key
  // is the layer's, then the layer over the framebuffer (frame_composition.h). Time does not move here.
  void draw(glm::ivec2 framebuffer_size);
  // --- Interactive and still frames (frame_quality.h) ---
  // With automatic quality (the window) draw() picks each frame's: interactive while something moves
  // and the setting is on, else still. Without (headless) the frame draws what set_frame_quality says.
  void set_automatic_quality(bool automatic) { automatic_quality_ = automatic; }
  void set_frame_quality(const FrameQuality& quality) { quality_ = quality; }
  const FrameQuality& frame_quality() const { return quality_; }
  // The window's still frames are multisampled (4); headless pictures are not.
  void set_still_samples(int samples);
  // Off (a headless picture): a frame without multisampling at full resolution draws straight into the
  // framebuffer instead of through the scene layer. On by default.
  void set_scene_layers(bool on) { composition_.set_layers(on); }
  InteractiveQuality& interactive_quality() { return interactive_quality_; }
  // How long the picture must rest before the still frame replaces the interactive one. Short, because a
  // still frame drawn in pieces is abandoned at the next input for the cost of one piece (~6 ms): 0.1 s
  // made the first full picture after a pause 50 ms later at every size (docs/performance.md).
  static constexpr double kStillDelayS = 0.05;
  // Something moves: a drag or pan whose last change is younger than kStillDelayS, a wheel zoom as
  // young, a spin, a snap, an animation.
  bool in_motion(double t_s) const;
  // A spin, a snap or an animation runs: motion that continues without input.
  bool moving_by_itself() const;
  // The picture on screen is an interactive frame, or the still frame's first picture without
  // multisampling, and nothing moves any more: the (antialiased) still frame is due.
  // Not while a still frame is drawn in pieces: draw_still_pieces() goes on with it.
  bool still_frame_due(double t_s) const {
    return (composition_.shown_interactive() || composition_.shown_draft()) && !in_motion(t_s) &&
           !composition_.still_pending();
  }
  // --- The still frame in pieces (the window; frame_composition.h) ---
  // On: a still frame is drawn in pieces of about FrameComposition::kPieceTargetMs between event polls,
  // shown when complete, abandoned when input changes the picture (handle) or the scene's key changes.
  void set_still_in_pieces(bool on) { still_in_pieces_ = on; }
  bool still_in_progress() const { return composition_.still_pending(); }
  // Draws pieces of the still frame in progress until budget_ms have passed (at least one); when it is
  // complete the picture is stale and the next frame shows it. during_frame: inside draw().
  void draw_still_pieces(double budget_ms, bool during_frame = false);
  // While the window is idle: prepares one of the scene layers a drag at framebuffer_size draws into —
  // the still frame's two (multisampled), the draft and the interactive frame at its present scale —
  // so that their first use in a drag allocates nothing (FrameComposition::prepare_layer). False when
  // they are all there; the host calls again while it returns true, one layer per idle turn.
  bool prepare_layers(glm::ivec2 framebuffer_size);
  FrameComposition& frame_composition() { return composition_; }
  const FrameComposition& frame_composition() const { return composition_; }
  // When the still frame falls due if nothing happens before (< 0: it does not wait on time).
  double still_frame_at_s() const;
  // --- Repainting only what changed ---
  // For the next draw only: the bound framebuffer still holds the last frame (the window's back buffer
  // age is 1), so draw() repaints only the viewport when the scene changed and `damage` (where the
  // panels changed: their layer is laid over again there). Without it every draw repaints everything.
  void set_framebuffer_kept(bool kept, const std::vector<PixelRect>& damage) {
    composition_.set_framebuffer_kept(kept, damage);
  }
  // Where the last draw repainted the framebuffer (disjoint; GL's origin): the panels are laid over
  // exactly these.
  const std::vector<PixelRect>& repainted() const { return composition_.repainted(); }
  // Repaints the whole framebuffer from the scene layer (a screenshot without panels).
  void repaint_all(glm::ivec2 framebuffer_size) { composition_.repaint_all(framebuffer_size); }
  // The last draw drew the scene (false: it showed the layer of the frame before again).
  bool scene_drawn() const { return composition_.scene_drawn(); }
  long long scene_draws() const { return composition_.scene_draws(); }
  // Simplified levels for interaction: built on a worker after set_model when set_builds_levels(true)
  // (the window; headless stills need none); wait_for_levels() blocks until they are there.
  void set_builds_levels(bool builds) { builds_levels_ = builds; }
  void wait_for_levels();
  bool levels_pending() const { return lod_builder_.busy(); }
  // What interaction draws, for the panel and `info`: the levels' triangle counts and a note.
  const std::vector<std::size_t>& level_triangles() const { return level_triangles_; }
  const std::string& levels_note() const { return levels_note_; }
  // advance() then draw(): one frame of the window or of a headless picture.
  void frame(double t_s, glm::ivec2 window_size, glm::ivec2 framebuffer_size);
  // True while something moves by itself (spin, snap, animation, loading, a pending pick): the host must
  // keep drawing. A drag is not: with the button held still nothing changes and nothing is drawn.
  bool animating() const;
  // A double-click pick waits for the next draw (it reads the depth buffer).
  bool pick_pending() const { return pick_pending_; }
  // A right or middle drag moves the camera.
  bool panning() const { return panning_; }
  // Set by handle()/open; cleared by frame(): the picture is stale.
  bool needs_redraw() const { return dirty_ || animating(); }
  void mark_dirty() { dirty_ = true; }
  HostRequests take_requests();
  double time_s() const { return last_time_s_; }  // of the last frame()
  // The frame-time readout the status line shows (the host measures it; 0 headless).
  void set_frame_ms(float ms) { frame_ms_ = ms; }
  float frame_ms() const { return frame_ms_; }

  // --- State the panels read and edit ---
  Trackball& trackball() { return trackball_; }
  const Trackball& trackball() const { return trackball_; }
  // The last left-button trackball drag (press to release), as the lab replays it.
  const std::optional<LabDrag>& last_drag() const { return drag_record_.last(); }
  ViewerSettings& settings() { return settings_; }
  CameraState& camera_state() { return camera_state_; }
  const CameraView& camera_view() const { return camera_view_; }
  glm::vec3 pivot() const { return pivot_; }
  // Line segments the panels add in world space for the next frame; cleared once drawn.
  LineBatch& world_lines() { return world_lines_; }
  // Solid rings the panels add in world space (the gimbals), drawn lit in their colours; kept until replaced.
  std::vector<SceneRing>& rings() { return rings_; }
  // The model drawn again (ghost copies: the interpolation comparison); kept until replaced.
  std::vector<GhostCopy>& ghosts() { return ghosts_; }
  // Draw only the ghosts, not the model itself (the comparison strips replace it).
  void set_hide_model(bool hide) { hide_model_ = hide; }
  // The model and its ghosts drawn as orientation * frame (unit): shown on other axes than its own, the
  // orientation unchanged (the Euler gimbals panel shows it in the lecture's frame).
  void set_model_frame(const glm::quat& frame);
  glm::quat model_frame() const { return model_frame_; }
  // A panel animates: keep drawing frames until the next frame() (which clears the request).
  void request_animation_frame() { animation_requested_ = true; }
  glm::quat axis_demo_rotation() const;
  // The panels' own state (typed text, interpolation keys, drift run); imgui.ini keeps part of it.
  PanelState& panel_state() { return panel_state_; }
  // The panels' input and output, kept from frame to frame so a steady frame allocates nothing.
  PanelContext& panel_context() { return panel_context_; }
  PanelOutput& panel_output() { return panel_output_; }

  // --- Picking ---
  // Double-click sets the rotation centre to the picked surface point; with axis_demo.pick_point armed, a
  // click sets the axis demo's pivot instead, and with basis_pick.pick_point the Change of basis panel's
  // point. The depth is read in the next frame(), after the model is drawn; a click on the background
  // changes nothing and says so in status().
  enum class PickTarget { rotation_centre, axis_pivot, basis_point };
  void pick_at(glm::vec2 window_px, PickTarget target);

 private:
  void apply_model_result(Expected<LoadedModel> result, const std::string& path);
  // The camera and the ball for the viewport as it is now (advance, and draw after the panels placed it).
  void update_view_geometry();
  void update_trackball_geometry(const ScreenRect& viewport);
  // The quality the window's frame draws (automatic quality): decided from the picture on screen.
  FrameQuality automatic_frame_quality(double t_s) const;
  SceneState scene_state(glm::ivec2 framebuffer_size, const FrameQuality& quality) const;
  // Draws scene_params_ into the layer or straight into the bound framebuffer (viewer_scene.cpp).
  void draw_scene(bool into_layer);
  // The part `range` of the pieces' order (viewer_scene.cpp) into the bound framebuffer, its region set.
  void draw_scene_content(const IndexRange& range);
  // The indices a still frame's pieces cover: the model's and each ghost's, and one for the rest.
  std::size_t still_index_count() const;
  const GpuMesh* ring_mesh(const glm::vec4& color);
  void apply_levels(InteractionMesh prepared);
  void set_flash(const std::string& text);
  void handle_key(const InputEvent& key, bool pointer_over_panel, bool text_field_active);
  void perform_due_keys(double t_s);  // the held text keys whose time came (typing_filter.h)
  void catch_up(double t_s);          // before input or a command at t_s: due keys act, a spin or snap stands at t_s
  static const char* flash_name(ViewerAction action);  // what a toggle's message calls its setting
  void set_view(const glm::quat& orientation);
  void begin_pan(glm::vec2 px);
  void resolve_pick(const PixelRect& viewport_px, glm::ivec2 window_size, glm::ivec2 framebuffer_size,
                    const glm::mat4& view_projection);

  Trackball trackball_;
  DragRecord drag_record_;  // the last drag, for the lab
  ViewerSettings settings_;
  CameraState camera_state_;
  CameraView camera_view_;
  glm::ivec2 window_size_{0};
  ScreenRect viewport_;
  bool viewport_set_ = false;
  MeshRenderer mesh_renderer_;
  LineRenderer line_renderer_;
  GpuMesh gpu_mesh_;
  long long mesh_generation_ = 0;  // counts uploads and added levels: part of the scene's key
  ModelLoader loader_;
  LodBuilder lod_builder_;
  bool builds_levels_ = false;
  std::vector<std::size_t> level_triangles_;
  std::string levels_note_;
  FrameComposition composition_;
  SceneDrawParams scene_params_;  // the last frame's, kept so a steady frame allocates nothing
  FrameQuality quality_;
  InteractiveQuality interactive_quality_;
  int still_samples_ = 0;
  bool automatic_quality_ = false;
  bool still_in_pieces_ = false;
  double last_motion_s_ = -1e9;  // the last drag, pan or zoom change
  LineBatch world_lines_;
  LineBatch screen_lines_;  // the trackball overlay, window units
  std::vector<GhostCopy> ghosts_;
  std::vector<SceneRing> rings_;
  // One torus per ring colour, uploaded when the colour first appears (a handful: the axes, lock, white).
  std::vector<std::pair<glm::vec4, std::unique_ptr<GpuMesh>>> ring_meshes_;
  bool hide_model_ = false;
  glm::quat model_frame_{1.0f, 0.0f, 0.0f, 0.0f};
  float frame_ms_ = 0.0f;
  bool animation_requested_ = false;
  PanelState panel_state_;
  PanelContext panel_context_;
  PanelOutput panel_output_;

  // Picking: a pending request, resolved in frame()
  bool pick_pending_ = false;
  PickTarget pick_target_ = PickTarget::rotation_centre;
  glm::vec2 pick_px_{0.0f};
  DoubleClick double_click_;
  TypingFilter typing_;

  std::string model_path_;
  Bounds bounds_;
  ModelSummary summary_;
  std::vector<std::string> warnings_;
  std::string status_;
  double status_since_s_ = 0.0;
  std::string flash_;
  double flash_since_s_ = 0.0;
  bool had_input_ = false;
  double now_s_ = 0.0;  // the latest time seen, from events and frames
  glm::vec3 pivot_{0.0f};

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
