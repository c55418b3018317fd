#include "viewer/viewer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/frame_target.h"
#include "viewer/file_camera.h"
#include "viewer/overlay_lines.h"
#include "viewer/scene_key.h"

namespace qv {

Viewer::Viewer() { camera_state_.tilt = camera_angle_tilt(settings_.camera_angle); }
Viewer::~Viewer() = default;

Expected<void> Viewer::init_gl() {
  if (Expected<void> meshes = mesh_renderer_.init(); !meshes) return meshes;
  if (Expected<void> lines = line_renderer_.init(); !lines) return lines;
  gl_ready_ = true;
  return {};
}

// --- Model ---

void Viewer::open_model(const std::string& path) {
  loader_.start(path);
  set_status("loading " + path);
}

void Viewer::apply_model_result(Expected<LoadedModel> result, const std::string& path) {
  if (!result) {
    set_status(result.error().message + (has_model() ? " (kept " + model_path_ + ")" : ""));
    return;
  }
  set_model(std::move(result->mesh), path, std::move(result->warnings), std::move(result->summary));
}

// By value on purpose: the CPU copy of a big mesh is freed as soon as it is uploaded, not when the
// caller's result goes out of scope.
void Viewer::set_model(MeshData mesh,  // NOLINT(performance-unnecessary-value-param)
                       const std::string& path, std::vector<std::string> warnings, ModelSummary summary) {
  if (gl_ready_) gpu_mesh_.upload(mesh);
  ++mesh_generation_;
  level_triangles_.clear();
  levels_note_.clear();
  interactive_quality_.reset(0, still_samples_, mesh.triangle_count());
  lod_builder_.cancel();
  bounds_ = mesh.bounds;
  pivot_ = bounds_.center;
  settings_.axis_demo.point = bounds_.center;
  model_path_ = path;
  warnings_ = std::move(warnings);
  summary_ = std::move(summary);
  camera_state_.file_camera = -1;  // a new file: its own cameras, from the framing
  set_status(warnings_.empty() ? "" : std::to_string(warnings_.size()) + " warning(s) while loading " + path);
  dirty_ = true;
  // The worker takes the CPU copy; it is freed when the levels are built.
  if (gl_ready_ && builds_levels_) lod_builder_.start(std::make_shared<MeshData>(std::move(mesh)));
}

void Viewer::apply_levels(InteractionMesh prepared) {
  if (!prepared.mesh) return;  // cancelled
  // The same triangles in drawing order: uploaded again, then the levels over its vertices.
  gpu_mesh_.upload(*prepared.mesh);
  prepared.mesh.reset();  // the CPU copy goes as soon as it is uploaded
  const LodSet& levels = prepared.levels;
  for (const LodLevel& level : levels.levels) gpu_mesh_.add_level(level.indices, level.submeshes, level.error);
  level_triangles_.clear();
  for (int i = 1; i <= gpu_mesh_.level_count(); ++i) level_triangles_.push_back(gpu_mesh_.triangle_count(i));
  levels_note_ = levels.note;
  ++mesh_generation_;
  interactive_quality_.reset(gpu_mesh_.level_count(), still_samples_, gpu_mesh_.triangle_count());
  dirty_ = true;  // the panels show the levels
}

void Viewer::wait_for_levels() {
  if (std::optional<InteractionMesh> prepared = lod_builder_.wait()) apply_levels(std::move(*prepared));
}

void Viewer::set_still_samples(int samples) {
  still_samples_ = samples > 1 ? samples : 0;
  interactive_quality_.reset(gpu_mesh_.level_count(), still_samples_, gpu_mesh_.triangle_count());
  if (!automatic_quality_) quality_ = interactive_quality_.still();
}

bool Viewer::moving_by_itself() const {
  return trackball_.spinning() || trackball_.snapping() || animation_requested_ ||
         (settings_.axis_demo.enabled && settings_.axis_demo.animate);
}

bool Viewer::in_motion(double t_s) const { return moving_by_itself() || t_s - last_motion_s_ < kStillDelayS; }

double Viewer::still_frame_at_s() const {
  if (!composition_.shown_interactive() || trackball_.spinning() || trackball_.snapping() || animation_requested_ ||
      last_motion_s_ < 0.0)
    return -1.0;
  return last_motion_s_ + kStillDelayS;
}

void Viewer::set_status(const std::string& text) {
  status_ = text;
  status_since_s_ = now_s_;
  dirty_ = true;
}

// --- Input ---

bool Viewer::handle(const InputEvent& e, bool ui_captured_mouse, bool ui_captured_keyboard) {
  const bool was_dirty = dirty_;
  dirty_ = false;
  catch_up(e.time_s);
  glm::vec2 px = e.position();
  using T = InputEvent::Type;
  if (!had_input_ && (e.type == T::press || e.type == T::key || e.type == T::scroll || e.type == T::drop)) {
    had_input_ = true;  // the "H: keys" hint goes
    dirty_ = true;
  }
  switch (e.type) {
    case InputEvent::Type::press:
      if (ui_captured_mouse) break;
      if (e.button == MouseButton::left) {
        if (settings_.axis_demo.pick_point || settings_.basis_pick.pick_point) {
          pick_at(px, settings_.axis_demo.pick_point ? PickTarget::axis_pivot : PickTarget::basis_point);
          break;
        }
        if (double_click_.press(e.time_s, px)) {
          pick_at(px, PickTarget::rotation_centre);
          break;
        }
        // A press stops a spin: the picture changes only if it was moving.
        bool was_moving = trackball_.spinning() || trackball_.snapping();
        trackball_.press(px, PressOptions{e.mods.shift}, e.time_s);
        if (trackball_.dragging())
          drag_record_.press(px, trackball_.viewport(), trackball_.ball(), trackball_.orientation(),
                             trackball_.camera_rotation());
        dirty_ = was_moving || settings_.show_overlay;  // the overlay shows the drag's start
      } else {
        begin_pan(px);
      }
      break;
    case InputEvent::Type::move:
      if (panning_) {
        float scale = 1.0f / std::max(camera_view_.ball_radius_px, 1.0f);
        glm::vec2 delta = (px - pan_start_px_) * scale;
        glm::vec2 pan = pan_start_ + glm::vec2(-delta.x, delta.y);
        dirty_ = pan != camera_state_.pan;
        camera_state_.pan = pan;
      } else {
        if (trackball_.dragging()) drag_record_.move(px);
        if (trackball_.move(px, e.time_s)) dirty_ = true;
      }
      break;
    case InputEvent::Type::release:
      if (panning_ && e.button != MouseButton::left) {
        panning_ = false;
      } else if (e.button == MouseButton::left && trackball_.dragging()) {
        trackball_.release(px, e.time_s);
        drag_record_.release(px);
        dirty_ = true;  // the drag's overlay goes; a flick starts a spin
      }
      break;
    case InputEvent::Type::scroll:
      if (ui_captured_mouse) break;
      camera_state_.zoom = clamp_zoom(camera_state_.zoom * std::pow(1.1f, static_cast<float>(e.scroll_y)));
      dirty_ = true;
      break;
    case InputEvent::Type::key: handle_key(e, ui_captured_mouse, ui_captured_keyboard); break;
    case InputEvent::Type::drop: open_model(e.text); break;
    case InputEvent::Type::resize: set_window_size({e.width, e.height}); break;
  }
  const bool changed = dirty_;
  // Input that changes the picture ends a still frame in progress: the next frame draws the new state.
  if (changed) composition_.abandon_still();
  // A change by the pointer or the wheel keeps the frames interactive for kStillDelayS; a release ends
  // the motion at once (a flick's spin keeps it going by itself).
  if (changed && (e.type == T::move || e.type == T::scroll) &&
      (trackball_.dragging() || panning_ || e.type == T::scroll))
    last_motion_s_ = e.time_s;
  if (e.type == T::release) last_motion_s_ = -1e9;
  dirty_ = dirty_ || was_dirty;
  return changed;
}

void Viewer::set_window_size(glm::ivec2 window_size) {
  if (window_size == window_size_) return;
  window_size_ = window_size;
  dirty_ = true;
}

void Viewer::set_viewport(const ScreenRect& viewport) {
  if (viewport_set_ && viewport == viewport_) return;
  viewport_ = viewport;
  viewport_set_ = true;
  dirty_ = true;
}

void Viewer::clear_viewport() {
  if (!viewport_set_) return;
  viewport_set_ = false;
  dirty_ = true;
}

ScreenRect Viewer::viewport() const {
  const float w = static_cast<float>(std::max(window_size_.x, 0)), h = static_cast<float>(std::max(window_size_.y, 0));
  if (!viewport_set_) return {0.0f, 0.0f, w, h};
  ScreenRect r;
  r.x = std::clamp(std::isfinite(viewport_.x) ? viewport_.x : 0.0f, 0.0f, w);
  r.y = std::clamp(std::isfinite(viewport_.y) ? viewport_.y : 0.0f, 0.0f, h);
  r.w = std::clamp(std::isfinite(viewport_.w) ? viewport_.w : 0.0f, 0.0f, w - r.x);
  r.h = std::clamp(std::isfinite(viewport_.h) ? viewport_.h : 0.0f, 0.0f, h - r.y);
  return r;
}

void Viewer::set_view_tilt(const glm::quat& tilt) {
  glm::quat t = glm::length(tilt) > 0.5f ? glm::normalize(tilt) : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  if (t == camera_state_.tilt) return;
  camera_state_.tilt = t;
  dirty_ = true;
}

void Viewer::set_camera_angle(CameraAngle angle) {
  settings_.camera_angle = angle;
  set_view_tilt(camera_angle_tilt(angle));
}

SettingValues Viewer::setting_values() const {
  return SettingValues{trackball_.settings(), settings_.interactive_frames, settings_.camera_angle};
}

void Viewer::take_setting_values(const SettingValues& values) {
  settings_.interactive_frames = values.interactive_frames;
  if (values.camera_angle != settings_.camera_angle) set_camera_angle(values.camera_angle);
  trackball_.set_settings(values.trackball);
}

void Viewer::set_model_frame(const glm::quat& frame) {
  const glm::quat f = glm::length(frame) > 0.5f ? glm::normalize(frame) : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  if (f == model_frame_) return;
  model_frame_ = f;
  dirty_ = true;
}

void Viewer::begin_pan(glm::vec2 px) {
  panning_ = true;
  pan_start_px_ = px;
  pan_start_ = camera_state_.pan;
}

HostRequests Viewer::take_requests() {
  HostRequests r = requests_;
  requests_ = {};
  return r;
}

bool Viewer::animating() const {
  return trackball_.spinning() || trackball_.snapping() || loader_.busy() ||
         (settings_.axis_demo.enabled && settings_.axis_demo.animate) || animation_requested_ || pick_pending_ ||
         typing_.holding();
}

glm::quat Viewer::axis_demo_rotation() const {
  const AxisDemoSettings& demo = settings_.axis_demo;
  float length = glm::length(demo.direction);
  if (!demo.enabled || !(length > 1e-6f) || !std::isfinite(demo.angle_deg)) return glm::quat(1, 0, 0, 0);
  return glm::angleAxis(glm::radians(demo.angle_deg), demo.direction / length);
}

// --- Frame ---

void Viewer::update_trackball_geometry(const ScreenRect& viewport) {
  // The trackball works in the viewport's size; its ball is placed in window units.
  trackball_.set_viewport(glm::vec2(viewport.w, viewport.h));
  // Drags turn about the axes of the camera the view is seen through: a file camera's node, else the
  // framing's, turned by the camera angle's tilt.
  const CameraSummary* file_camera = active_file_camera();
  trackball_.set_camera_rotation(file_camera ? glm::quat(file_camera->rotation) : glm::conjugate(camera_state_.tilt));
  const glm::vec2 middle(viewport.x + 0.5f * viewport.w, viewport.y + 0.5f * viewport.h);
  if (settings_.ball_follows_model && has_model()) {
    // The ball sits on the rotation centre's projection (the model centre until a double-click moves it).
    glm::vec4 clip = camera_view_.projection * camera_view_.view * glm::vec4(pivot_, 1.0f);
    glm::vec2 ndc = clip.w > 0.0f ? glm::vec2(clip) / clip.w : glm::vec2(0.0f);
    glm::vec2 size(std::max(viewport.w, 1.0f), std::max(viewport.h, 1.0f));
    trackball_.set_ball_center(
        {viewport.x + (ndc.x * 0.5f + 0.5f) * size.x, viewport.y + (0.5f - ndc.y * 0.5f) * size.y});
    TrackballSettings s = trackball_.settings();
    float half_short = 0.5f * std::max(1.0f, std::min(viewport.w, viewport.h));
    float fraction = std::clamp(camera_view_.ball_radius_px / half_short, 0.05f, 4.0f);
    if (std::abs(fraction - s.radius_fraction) > 1e-4f && !trackball_.dragging()) {
      s.radius_fraction = fraction;
      trackball_.set_settings(s);
      dirty_ = true;  // the panels show the new fit in the next frame
    }
  } else {
    trackball_.set_ball_center(middle);
  }
}

void Viewer::frame(double t_s, glm::ivec2 window_size, glm::ivec2 framebuffer_size) {
  set_window_size(window_size);
  advance(t_s);
  draw(framebuffer_size);
}

const CameraSummary* Viewer::active_file_camera() const {
  const int index = camera_state_.file_camera;
  if (index < 0 || size_t(index) >= summary_.cameras.size()) return nullptr;
  const CameraSummary& camera = summary_.cameras[size_t(index)];
  return camera.placed ? &camera : nullptr;
}

void Viewer::advance(double t_s) {
  now_s_ = std::max(now_s_, t_s);
  perform_due_keys(t_s);
  if (auto result = loader_.poll()) apply_model_result(std::move(*result), loader_.path());
  if (std::optional<InteractionMesh> prepared = lod_builder_.poll()) apply_levels(std::move(*prepared));
  if (!status_.empty() && !loader_.busy() && now_s_ - status_since_s_ > kStatusLifetimeS) set_status("");

  if (!flash_.empty() && now_s_ - flash_since_s_ > kFlashLifetimeS) {
    flash_.clear();
    dirty_ = true;
  }
  update_view_geometry();
  trackball_.update(t_s);  // a spin slower than a pixel a frame at the rim ends there (spin.h)

  AxisDemoSettings& demo = settings_.axis_demo;
  if (demo.enabled && demo.animate) {
    if (axis_demo_last_s_ >= 0.0)
      demo.angle_deg =
          std::fmod(demo.angle_deg + demo.speed_deg_s * static_cast<float>(t_s - axis_demo_last_s_), 360.0f);
    axis_demo_last_s_ = t_s;
  } else {
    axis_demo_last_s_ = -1.0;
  }
  last_time_s_ = t_s;
}

void Viewer::update_view_geometry() {
  const ScreenRect view = viewport();
  camera_view_ = active_file_camera() ? file_camera_view(*active_file_camera(), bounds_, view)
                                      : frame_camera(bounds_, camera_state_, view);
  update_trackball_geometry(view);
}

FrameQuality Viewer::automatic_frame_quality(double t_s) const {
  // A comparison playing (its copies replace the model, nothing else moves) keeps the still picture: the
  // copies' detail is what it shows.
  const bool comparison_playing = hide_model_ && !trackball_.dragging() && !trackball_.spinning() &&
                                  !trackball_.snapping() && t_s - last_motion_s_ >= kStillDelayS;
  if (settings_.interactive_frames && in_motion(t_s) && !comparison_playing) return interactive_quality_.interactive();
  // Progressive: after an interactive frame that was not the full picture (a simplified level, fewer
  // samples, a smaller scale) the still frame comes in two, the full mesh at full resolution without
  // multisampling first (a third of the time at 1M triangles), antialiased in the next frame. Decided
  // from the frame on screen.
  const bool from_unsampled = still_samples_ > 1 && composition_.shown_interactive() && composition_.shown_reduced();
  return from_unsampled ? interactive_quality_.draft_still() : interactive_quality_.still();
}

SceneState Viewer::scene_state(glm::ivec2 framebuffer_size, const FrameQuality& quality) const {
  SceneState s;
  s.framebuffer_size = framebuffer_size;
  s.window_size = window_size_;
  s.viewport = viewport();
  s.quality = quality;
  s.mesh_generation = mesh_generation_;
  s.hide_model = hide_model_;
  s.orientation = trackball_.orientation();
  s.model_frame = model_frame_;
  s.pivot = pivot_;
  s.model_radius = bounds_.radius;
  s.camera = camera_view_;
  s.tilt = camera_state_.tilt;
  const CameraSummary* file_camera = active_file_camera();
  if (file_camera) s.file_camera_rotation = glm::quat(file_camera->rotation);
  s.axis_rotation = axis_demo_rotation();
  s.ghosts = &ghosts_;
  s.rings = &rings_;
  s.world_lines = &world_lines_;
  s.overlay_lines = settings_.show_overlay ? &screen_lines_ : nullptr;
  return s;
}

void Viewer::draw(glm::ivec2 framebuffer_size) {
  // The panels ran after advance() and may have moved the viewport: the camera and the ball follow it.
  update_view_geometry();
  if (automatic_quality_) quality_ = automatic_frame_quality(last_time_s_);
  dirty_ = false;
  animation_requested_ = false;  // the panels ask again after this frame if they still animate
  composition_.begin_frame();
  if (!gl_ready_ || framebuffer_size.x <= 0 || framebuffer_size.y <= 0) return;  // minimised: nothing to draw

  // A pick reads the depth of the picture the user clicked on: drawn whole, at full size.
  const FrameQuality quality = pick_pending_ ? FrameQuality{} : quality_;
  screen_lines_.clear();
  if (settings_.show_overlay) build_overlay_lines(trackball_, screen_lines_);
  compute_scene_params(scene_state(framebuffer_size, quality), settings_, scene_params_);
  // A still frame draws the coarsest level whose error stays under half a pixel: the same picture, for
  // less (ghosts are drawn no larger than the model and share it). Chosen before the key is taken.
  if (!quality.interactive)
    scene_params_.lod_level =
        still_level(gpu_mesh_, scene_params_.model, {scene_params_.view_px.w, scene_params_.view_px.h});
  world_lines_.clear();  // the panels add them again for the next frame
  if (composition_.draws_direct(scene_params_)) {
    draw_scene(false);
    composition_.drew_direct(framebuffer_size);
  } else {
    const std::uint64_t key = scene_key(scene_params_);
    if (composition_.still_pending() && composition_.still_key() != key) composition_.abandon_still();
    if (pick_pending_ || !composition_.layer_holds(key)) {
      if (still_in_pieces_ && !pick_pending_ && !quality.interactive) {
        // The still frame between event polls: begun here, finished by draw_still_pieces() (at once if it
        // is quick); until then the layer shows the picture before.
        if (!composition_.still_pending())
          composition_.start_still(key, still_index_count(), quality, scene_params_.layer_size);
        draw_still_pieces(FrameComposition::kPieceTargetMs, true);
      } else {
        draw_scene(true);
        composition_.drew_into_layer(key);
      }
    }
    composition_.present(scene_params_);
  }
  // The picture on screen changes only when a still frame in pieces is complete.
  if (!composition_.still_pending()) composition_.shown(quality, still_samples_);
}

void Viewer::set_flash(const std::string& text) {
  flash_ = text;
  flash_since_s_ = now_s_;
  dirty_ = true;
}

}  // namespace qv
