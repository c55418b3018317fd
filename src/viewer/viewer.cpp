#include "viewer/viewer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "math/rotation_spec.h"
#include "mesh/shapes.h"
#include "render/frame_target.h"
#include "render/pixel_rects.h"
#include "ui/axis_demo.h"
#include "viewer/file_camera.h"
#include "viewer/overlay_lines.h"
#include "viewer/scene_key.h"

namespace qv {
namespace {

// Towards the light, in camera space: upper left, in front.
const glm::vec3 kLightFromCamera = glm::normalize(glm::vec3(-0.45f, 0.65f, 0.6f));

}  // namespace

Viewer::Viewer() = default;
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
  interactive_quality_.reset(0, still_samples_);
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
  for (const LodLevel& level : levels.levels) gpu_mesh_.add_level(level.indices, level.submeshes);
  level_triangles_.clear();
  for (int i = 1; i <= gpu_mesh_.level_count(); ++i) level_triangles_.push_back(gpu_mesh_.triangle_count(i));
  levels_note_ = levels.note;
  ++mesh_generation_;
  interactive_quality_.reset(gpu_mesh_.level_count(), still_samples_);
  dirty_ = true;  // the panels show the levels
}

void Viewer::wait_for_levels() {
  if (std::optional<InteractionMesh> prepared = lod_builder_.wait()) apply_levels(std::move(*prepared));
}

void Viewer::set_still_samples(int samples) {
  still_samples_ = samples > 1 ? samples : 0;
  interactive_quality_.reset(gpu_mesh_.level_count(), still_samples_);
  if (!automatic_quality_) quality_ = interactive_quality_.still();
}

bool Viewer::moving_by_itself() const {
  return trackball_.spinning() || trackball_.snapping() || animation_requested_ ||
         (settings_.axis_demo.enabled && settings_.axis_demo.animate);
}

bool Viewer::in_motion(double t_s) const { return moving_by_itself() || t_s - last_motion_s_ < kStillDelayS; }

double Viewer::still_frame_at_s() const {
  if (!shown_interactive_ || trackball_.spinning() || trackball_.snapping() || animation_requested_ ||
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
  now_s_ = std::max(now_s_, e.time_s);
  const bool was_dirty = dirty_;
  dirty_ = false;
  perform_due_keys(e.time_s);
  // A spin or snap stands where it is at the event's own time, not at the last frame's.
  if (trackball_.spinning() || trackball_.snapping()) dirty_ = trackball_.update(e.time_s);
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
          drag_record_.press(px, trackball_.viewport(), trackball_.ball(), trackball_.orientation());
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
    case InputEvent::Type::orient: {
      Expected<ParsedRotation> parsed = parse_rotation_spec(e.text);
      if (!parsed) {
        set_status("orientation refused: " + parsed.error().message);
        break;
      }
      glm::quat q(parsed->rotation);
      if (e.undo_step) {
        trackball_.turn_to(q);
      } else {
        trackball_.set_orientation(q);
      }
      dirty_ = true;
      break;
    }
  }
  const bool changed = dirty_;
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
  trackball_.set_camera_rotation(glm::conjugate(camera_state_.tilt));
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
  const ScreenRect view = viewport();
  camera_view_ = active_file_camera() ? file_camera_view(*active_file_camera(), bounds_, view)
                                      : frame_camera(bounds_, camera_state_, view);
  update_trackball_geometry(view);
  trackball_.update(t_s);
  // A damped spin whose whole remaining travel moves the ball's rim less than half a pixel is over: the
  // trackball would turn it on for seconds more, invisibly, and the still frame waits for it.
  if (trackball_.spinning() && !trackball_.dragging()) {
    const TrackballSettings& s = trackball_.settings();
    const double rim_px_s =
        trackball_.spin_speed_rad_s() * std::max(trackball_.ball().radius_px.x, trackball_.ball().radius_px.y);
    if (s.spin_half_life_s > 0.0f && rim_px_s * s.spin_half_life_s / std::log(2.0) < 0.5) {
      trackball_.cancel();  // not dragging: stops the spin, nothing else
      dirty_ = true;
    }
  }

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
  if (automatic_quality_) {
    // Progressive: after an interactive frame that was not the full picture (a simplified level, fewer
    // samples, a smaller scale) the still frame comes in two, the full mesh at full resolution without
    // multisampling first (a third of the time at 1M triangles), antialiased in the next frame. Decided
    // from the frame on screen, so advancing twice before a draw decides the same.
    const bool from_unsampled = still_samples_ > 1 && shown_interactive_ && shown_reduced_;
    if (settings_.interactive_frames && in_motion(t_s))
      quality_ = interactive_quality_.interactive();
    else
      quality_ = from_unsampled ? interactive_quality_.draft_still() : interactive_quality_.still();
  }
}

// Whether a frame drew less than the full picture: a simplified level, fewer samples, a smaller scale.
static bool reduced(const FrameQuality& quality, int still_samples) {
  return quality.lod_level != 0 || quality.samples < still_samples || quality.scale < 1.0f;
}

// The viewport in framebuffer pixels, GL's origin (bottom-left), rounded outwards to whole pixels.
static PixelRect framebuffer_rect(const ScreenRect& r, glm::ivec2 window_size, glm::ivec2 framebuffer_size) {
  glm::vec2 scale = glm::vec2(framebuffer_size) / glm::max(glm::vec2(window_size), glm::vec2(1.0f));
  int x0 = static_cast<int>(std::floor(r.x * scale.x)), x1 = static_cast<int>(std::ceil(r.right() * scale.x));
  int top = static_cast<int>(std::floor(r.y * scale.y)), bottom = static_cast<int>(std::ceil(r.bottom() * scale.y));
  x0 = std::clamp(x0, 0, framebuffer_size.x), x1 = std::clamp(x1, x0, framebuffer_size.x);
  top = std::clamp(top, 0, framebuffer_size.y), bottom = std::clamp(bottom, top, framebuffer_size.y);
  return {x0, framebuffer_size.y - bottom, x1 - x0, bottom - top};
}

void Viewer::draw(glm::ivec2 framebuffer_size) {
  const glm::ivec2 window_size = window_size_;
  dirty_ = false;
  animation_requested_ = false;  // the panels ask again after this frame if they still animate
  scene_drawn_ = false;
  repainted_.clear();
  if (!gl_ready_ || framebuffer_size.x <= 0 || framebuffer_size.y <= 0) return;  // minimised: nothing to draw
  const AxisDemoSettings& demo = settings_.axis_demo;

  // A pick reads the depth of the picture the user clicked on: drawn whole, at full size.
  FrameQuality quality = quality_;
  if (pick_pending_) quality = FrameQuality{};
  const float scale = std::clamp(quality.scale, InteractiveQuality::kMinScale, 1.0f);
  const glm::ivec2 layer_size =
      scale < 1.0f ? glm::max(glm::ivec2(glm::ceil(glm::vec2(framebuffer_size) * scale)), glm::ivec2(1))
                   : framebuffer_size;
  const ScreenRect view = viewport();
  const PixelRect view_px = framebuffer_rect(view, window_size, layer_size);

  glm::quat q = trackball_.orientation();
  // The camera's axes in world: the tilt undone, or the file camera's node rotation.
  const CameraSummary* file_camera = active_file_camera();
  const glm::quat camera_axes =
      file_camera ? glm::normalize(glm::quat(file_camera->rotation)) : glm::conjugate(camera_state_.tilt);
  const glm::vec3 light_world = camera_axes * kLightFromCamera;
  MeshDrawParams params;
  params.pivot = pivot_;
  params.projection = camera_view_.projection;
  params.axis_rotation = axis_demo_rotation();
  params.axis_pivot = demo.point;
  if (demo.enabled && demo.shader_form == AxisShaderForm::matrix) {  // the same turn, as the literal composite
    params.axis_as_matrix = true;
    params.axis_matrix = glm::mat4(axis_demo_composite(demo));
  }
  if (settings_.orbit_camera) {
    // The camera orbits the pivot by q^-1: the same picture as turning the object by q, but the light
    // travels with the camera, so the model's shading stays put.
    glm::mat4 orbit =
        glm::translate(glm::mat4(1.0f), pivot_) * glm::mat4_cast(q) * glm::translate(glm::mat4(1.0f), -pivot_);
    params.view = camera_view_.view * orbit;
    params.orientation = model_frame_;
    params.eye_world = pivot_ + glm::conjugate(q) * (camera_view_.eye - pivot_);
    params.light_dir_world = glm::conjugate(q) * light_world;
  } else {
    params.orientation = glm::normalize(q * model_frame_);
    params.view = camera_view_.view;
    params.eye_world = camera_view_.eye;
    params.light_dir_world = light_world;
  }
  params.pbr = settings_.shading == Shading::pbr;
  // The rig and the environment are fixed to the camera; in orbit mode its axes turn by q^-1 as well.
  params.rig_to_world = glm::mat3_cast(settings_.orbit_camera ? glm::conjugate(q) * camera_axes : camera_axes);

  // The axis lives in the frame the model is drawn in (the orbit included); the panels' lines are in the
  // scene as seen with the object turned (gimbal rings follow the orientation, not the camera).
  axis_lines_.clear();
  if (demo.enabled && demo.draw_axis && glm::length(demo.direction) > 1e-6f) {
    glm::vec3 d = glm::normalize(demo.direction) * std::max(bounds_.radius, 1e-3f) * 1.6f;
    axis_lines_.segment(demo.point - d, demo.point + d, {1.0f, 0.85f, 0.2f, 1.0f});
  }
  screen_lines_.clear();
  if (settings_.show_overlay) build_overlay_lines(trackball_, screen_lines_);

  // Everything the draw calls below depend on.
  SceneKey key;
  key.add(layer_size).add(framebuffer_size).add(window_size).add(view_px.x).add(view_px.y).add(view_px.w);
  key.add(view_px.h).add(quality.lod_level).add(quality.samples).add(scale).add(mesh_generation_);
  key.add(settings_.background).add(int(hide_model_)).add(int(settings_.show_overlay)).add(view);
  key.add(params.orientation).add(params.pivot).add(params.axis_rotation).add(params.axis_pivot);
  key.add(int(params.axis_as_matrix)).add(params.axis_matrix).add(params.view).add(params.projection);
  key.add(params.eye_world).add(params.light_dir_world).add(int(params.pbr)).add(params.rig_to_world);
  key.add(camera_view_.view).add(camera_view_.eye).add(camera_state_.tilt);
  key.add_all(ghosts_).add_all(rings_).add_all(axis_lines_.vertices).add_all(world_lines_.vertices);
  key.add_all(screen_lines_.vertices);
  // A headless still picture draws straight into the framebuffer: one frame has nothing to show again,
  // and llvmpipe compiles its copy shader anew in every process (~30 ms).
  const bool direct = !scene_layers_ && quality.samples <= 1 && scale == 1.0f;
  if (direct) {
    draw_scene(view_px, layer_size, params, scale, false);
    scene_layer_.invalidate();
    scene_drawn_ = true;
    ++scene_draws_;
    world_lines_.clear();
    shown_interactive_ = quality.interactive;
    shown_draft_ = !quality.interactive && quality.samples < still_samples_;
    shown_reduced_ = reduced(quality, still_samples_);
    repainted_.assign(1, PixelRect{0, 0, framebuffer_size.x, framebuffer_size.y});
    repainted_size_ = {0, 0};  // the next frame through the layer repaints everything
    framebuffer_kept_ = false;
    damage_.clear();
    return;
  }
  if (pick_pending_ || !scene_layer_.valid() || key.value() != scene_key_) {
    // Lines keep their width on screen when the scene is drawn smaller and stretched (at least a pixel
    // of the layer: thinner ones break up).
    draw_scene(view_px, layer_size, params, scale, true);
    scene_key_ = key.value();
    scene_drawn_ = true;
    ++scene_draws_;
  }
  world_lines_.clear();
  // A layer shown again has the picture this quality draws (the key holds it).
  shown_interactive_ = quality.interactive;
  shown_draft_ = !quality.interactive && quality.samples < still_samples_;
  shown_reduced_ = reduced(quality, still_samples_);

  // Repaint: everything, or only the viewport if the scene changed and where the panels changed.
  const PixelRect view_out = framebuffer_rect(view, window_size, framebuffer_size);
  repainted_.clear();
  if (!framebuffer_kept_ || framebuffer_size != repainted_size_ || view_out != repainted_view_) {
    repainted_.push_back({0, 0, framebuffer_size.x, framebuffer_size.y});
  } else {
    if (scene_drawn_) repainted_.push_back(view_out);
    repainted_.insert(repainted_.end(), damage_.begin(), damage_.end());
    merge_rects(repainted_);
  }
  for (const PixelRect& r : repainted_) scene_layer_.present(framebuffer_size, r);
  repainted_size_ = framebuffer_size;
  repainted_view_ = view_out;
  framebuffer_kept_ = false;
  damage_.clear();
}

void Viewer::set_framebuffer_kept(bool kept, const std::vector<PixelRect>& damage) {
  framebuffer_kept_ = kept;
  damage_.assign(damage.begin(), damage.end());
}

void Viewer::repaint_all(glm::ivec2 framebuffer_size) {
  repainted_.assign(1, PixelRect{0, 0, framebuffer_size.x, framebuffer_size.y});
  scene_layer_.present(framebuffer_size, repainted_.front());
}

void Viewer::draw_scene(const PixelRect& view_px, glm::ivec2 layer_size, const MeshDrawParams& params, float line_scale,
                        bool into_layer) {
  const FrameQuality quality = pick_pending_ ? FrameQuality{} : quality_;
  if (into_layer) scene_layer_.begin(layer_size, quality.samples);
  begin_frame(layer_size, settings_.background);
  // A window of a pixel or two (or a viewport the panels squeezed to nothing) shows only the background.
  const ScreenRect view = viewport();
  if (view_px.w < 2 || view_px.h < 2 || window_size_.x < 2 || window_size_.y < 2) {
    pick_pending_ = false;
    if (into_layer) scene_layer_.end();
    return;
  }
  set_draw_region(view_px);
  const glm::mat4 view_projection = params.projection * params.view;
  if (!hide_model_) mesh_renderer_.draw(gpu_mesh_, params, quality.lod_level);
  if (pick_pending_) {
    resolve_pick(view_px, window_size_, layer_size, view_projection);
    dirty_ = true;  // the next frame draws the still picture again, multisampled if it was
  }
  const CameraSummary* file_camera = active_file_camera();
  const glm::quat camera_axes =
      file_camera ? glm::normalize(glm::quat(file_camera->rotation)) : glm::conjugate(camera_state_.tilt);
  for (const GhostCopy& ghost : ghosts_) {
    // Ghosts show absolute orientations, so they are drawn as in rotate-object mode whatever the camera
    // does: turned about the pivot, shrunk about it, then moved by the offset.
    MeshDrawParams g = params;
    g.orientation = glm::normalize(ghost.orientation * model_frame_);
    g.axis_rotation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    g.axis_as_matrix = false;
    g.view = camera_view_.view * glm::translate(glm::mat4(1.0f), pivot_ + ghost.offset) *
             glm::scale(glm::mat4(1.0f), glm::vec3(ghost.scale)) * glm::translate(glm::mat4(1.0f), -pivot_);
    g.eye_world = camera_view_.eye;
    g.light_dir_world = camera_axes * kLightFromCamera;
    g.rig_to_world = glm::mat3_cast(camera_axes);
    mesh_renderer_.draw(gpu_mesh_, g, quality.lod_level);
  }
  draw_rings(params);
  line_renderer_.draw(axis_lines_, view_projection, false, std::max(2.0f * line_scale, 1.0f));
  line_renderer_.draw(world_lines_, camera_view_.projection * camera_view_.view, false,
                      std::max(2.0f * line_scale, 1.0f));
  if (settings_.show_overlay) draw_overlay(view, line_scale);
  reset_draw_region(layer_size);
  if (into_layer) scene_layer_.end();
}

void Viewer::draw_rings(const MeshDrawParams& base) {
  // A ring is the unit torus turned into its frame (u, v, u x v), scaled and moved to its centre, lit as
  // the model is in rotate-object mode.
  constexpr float kTubeRatio = 0.035f;
  for (const SceneRing& ring : rings_) {
    GpuMesh* mesh = nullptr;
    for (auto& [color, m] : ring_meshes_)
      if (color == ring.color) mesh = m.get();
    if (!mesh) {
      if (ring_meshes_.size() >= 16) continue;  // a panel sending ever new colours must not grow this
      ring_meshes_.emplace_back(ring.color, std::make_unique<GpuMesh>());
      mesh = ring_meshes_.back().second.get();
      mesh->upload(make_torus(kTubeRatio, 96, 12, ring.color));
    }
    glm::vec3 u = glm::normalize(ring.u), v = glm::normalize(ring.v - glm::dot(ring.v, u) * u);
    if (!std::isfinite(u.x) || !std::isfinite(v.x) || !(ring.radius > 0.0f)) continue;
    MeshDrawParams p = base;
    p.orientation = glm::normalize(glm::quat_cast(glm::mat3(u, v, glm::cross(u, v))));
    p.pivot = glm::vec3(0.0f);
    p.axis_rotation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    p.axis_as_matrix = false;
    p.view = camera_view_.view * glm::translate(glm::mat4(1.0f), ring.center) *
             glm::scale(glm::mat4(1.0f), glm::vec3(ring.radius));
    p.eye_world = camera_view_.eye;
    p.light_dir_world = glm::conjugate(camera_state_.tilt) * kLightFromCamera;
    p.pbr = false;  // the rings are diagram, drawn in the teaching shading whatever the model's
    mesh_renderer_.draw(*mesh, p);
  }
}

void Viewer::draw_overlay(const ScreenRect& view, float line_scale) {
  // The overlay is in window units (screen_lines_, built in draw()); the GL viewport is the 3D viewport,
  // so the projection spans it.
  glm::mat4 to_clip =
      glm::ortho(view.x, view.x + std::max(view.w, 1.0f), view.y + std::max(view.h, 1.0f), view.y, -1.0f, 1.0f);
  line_renderer_.draw(screen_lines_, to_clip, false, std::max(1.5f * line_scale, 1.0f));
}

void Viewer::set_flash(const std::string& text) {
  flash_ = text;
  flash_since_s_ = now_s_;
  dirty_ = true;
}

}  // namespace qv
