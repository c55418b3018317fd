// The viewer's actions: which keys reach the view, and what each key of the key table (and each panel
// button, a RunAction command of the same action: viewer_command.h) does to the orientation, the trackball
// settings, the camera and the host.
#include <cstdio>

#include <glm/gtc/quaternion.hpp>

#include "viewer/typing_filter.h"
#include "viewer/viewer.h"

namespace qv {
namespace {

// The orientation that shows the face whose outward normal is `toward_viewer` (object space) to the
// camera, with `up` (object space) pointing up.
glm::quat view_orientation(glm::vec3 toward_viewer, glm::vec3 up) {
  // Columns: the object vectors that must land on world x, y, z; the rotation is the inverse (transpose).
  glm::mat3 m(glm::cross(up, toward_viewer), up, toward_viewer);
  return glm::normalize(glm::quat_cast(glm::transpose(m)));
}

}  // namespace

void Viewer::set_view(const glm::quat& orientation) {
  trackball_.turn_to(orientation);  // one undo step, like a drag
  dirty_ = true;
}

// --- Keys: where the pointer is, and typing that missed its field (typing_filter.h) ---

void Viewer::handle_key(const InputEvent& e, bool pointer_over_panel, bool text_field_active) {
  const KeyBinding* binding = find_binding(e.key, e.mods);
  // Only quitting is never taken from the user.
  if (panels_keep_key(e, pointer_over_panel, text_field_active)) {
    if (binding && binding->action == ViewerAction::quit) perform(binding->action, e.time_s);
    return;
  }
  if (!is_text_key(e)) {
    if (binding) perform(binding->action, e.time_s);
    return;
  }
  switch (typing_.add(e)) {
    case TypingFilter::Outcome::now:
      if (binding) perform(binding->action, e.time_s);
      break;
    case TypingFilter::Outcome::held: break;
    case TypingFilter::Outcome::dropped:
      set_status("typing ignored: " + std::to_string(typing_.dropped()) + " keys less than " +
                 std::to_string(static_cast<int>(TypingFilter::kMaxGapS * 1000)) +
                 " ms apart are text, not mode keys (click a field to type into it)");
      break;
  }
}

void Viewer::end_of_input(double t_s) {
  for (const InputEvent& key : typing_.take_held())
    if (const KeyBinding* binding = find_binding(key.key, key.mods)) perform(binding->action, t_s);
}

void Viewer::perform_due_keys(double t_s) {
  double due_s = 0.0;
  for (const InputEvent& key : typing_.take_due(t_s, due_s))
    if (const KeyBinding* binding = find_binding(key.key, key.mods)) perform(binding->action, due_s);
}

// --- Actions ---

void Viewer::perform(ViewerAction action, double t_s) {
  using A = ViewerAction;
  TrackballSettings s = trackball_.settings();
  bool settings_changed = false;
  switch (action) {
    case A::cancel:
      // Esc never quits: it stops what is under way, else closes what is open.
      if (trackball_.dragging() || trackball_.spinning() || trackball_.snapping())
        trackball_.cancel();
      else if (settings_.show_help)
        settings_.show_help = false;
      else if (settings_.axis_demo.pick_point || settings_.basis_pick.pick_point)
        settings_.axis_demo.pick_point = settings_.basis_pick.pick_point = false;
      else if (!status_.empty())
        set_status("");
      break;
    case A::quit: requests_.quit = true; break;
    case A::reset:
      trackball_.reset();
      camera_state_ = CameraState{camera_state_.fov_y_deg, 1.0f, glm::vec2(0.0f), CameraState{}.margin,
                                  camera_state_.tilt};  // the tilt is the panels' (the gimbal view)
      pivot_ = bounds_.center;
      // Everything else that turns the model returns to its start too: the arbitrary-axis turn.
      settings_.axis_demo.angle_deg = 0.0f;
      settings_.axis_demo.animate = false;
      set_status("");  // the rotation-centre notice no longer holds
      break;
    case A::undo: trackball_.undo(); break;
    case A::redo: trackball_.redo(); break;
    case A::snap_canonical: trackball_.snap_to_nearest_canonical(t_s); break;
    case A::upright: trackball_.turn_upright(t_s); break;
    case A::view_front: set_view(glm::quat(1, 0, 0, 0)); break;
    case A::view_back: set_view(view_orientation({0, 0, -1}, {0, 1, 0})); break;
    case A::view_right: set_view(view_orientation({1, 0, 0}, {0, 1, 0})); break;
    case A::view_left: set_view(view_orientation({-1, 0, 0}, {0, 1, 0})); break;
    case A::view_top: set_view(view_orientation({0, 1, 0}, {0, 0, -1})); break;
    case A::view_bottom: set_view(view_orientation({0, -1, 0}, {0, 0, 1})); break;
    case A::cycle_mode:
      s.mode = s.mode == DragMode::absolute      ? DragMode::incremental
               : s.mode == DragMode::incremental ? DragMode::turntable
                                                 : DragMode::absolute;
      settings_changed = true;
      break;
    case A::cycle_angle_rule:
      s.angle = s.angle == ArcAngle::single ? ArcAngle::doubled : ArcAngle::single;
      settings_changed = true;
      break;
    case A::cycle_surface:
      s.surface = s.surface == ProjectionSurface::sphere ? ProjectionSurface::bell
                  : s.surface == ProjectionSurface::bell ? ProjectionSurface::arcball
                                                         : ProjectionSurface::sphere;
      settings_changed = true;
      break;
    case A::toggle_ellipse:
      s.ball = s.ball == BallShape::circle ? BallShape::ellipse : BallShape::circle;
      settings_changed = true;
      break;
    case A::toggle_spin:
      s.spin = !s.spin;
      settings_changed = true;
      break;
    case A::cycle_frame:
      s.frame = s.frame == RotationFrame::world ? RotationFrame::object : RotationFrame::world;
      settings_changed = true;
      break;
    case A::toggle_axis_snap:
      s.snap_deg = s.snap_deg > 0.0f ? 0.0f : 10.0f;
      settings_changed = true;
      break;
    case A::toggle_overlay: settings_.show_overlay = !settings_.show_overlay; break;
    case A::cycle_camera: {
      // The framing (-1), then each placed camera of the file in order, then the framing again.
      const int count = int(summary_.cameras.size());
      int next = camera_state_.file_camera;
      do {
        next = next + 1 >= count ? -1 : next + 1;
      } while (next >= 0 && !summary_.cameras[size_t(next)].placed);
      camera_state_.file_camera = next;
      break;
    }
    case A::toggle_shading: settings_.shading = settings_.shading == Shading::pbr ? Shading::flat : Shading::pbr; break;
    case A::toggle_camera_angle:
      set_camera_angle(settings_.camera_angle == CameraAngle::three_quarter ? CameraAngle::straight_on
                                                                            : CameraAngle::three_quarter);
      break;
    case A::toggle_panels: settings_.show_panels = !settings_.show_panels; break;
    case A::toggle_help: settings_.show_help = !settings_.show_help; break;
    case A::screenshot:
    case A::screenshot_no_panels:
      requests_.screenshot = true;
      requests_.screenshot_with_panels = action == A::screenshot;
      break;
    case A::toggle_recording: requests_.toggle_recording = true; break;
    case A::reload:
      if (!model_path_.empty()) open_model(model_path_);
      break;
    case A::zoom_in: camera_state_.zoom = clamp_zoom(camera_state_.zoom * 1.25f); break;
    case A::zoom_out: camera_state_.zoom = clamp_zoom(camera_state_.zoom / 1.25f); break;
  }
  if (settings_changed) trackball_.set_settings(s);
  // Every toggle says on the view what it set: with the panels hidden there is no other sign.
  const std::string state = action_state(action);
  if (!state.empty()) set_flash(std::string(flash_name(action)) + ": " + state);
  dirty_ = true;
}

const char* Viewer::flash_name(ViewerAction action) {
  using A = ViewerAction;
  switch (action) {
    case A::cycle_mode: return "drag";
    case A::cycle_angle_rule: return "angle";
    case A::cycle_surface: return "surface";
    case A::toggle_ellipse: return "ball";
    case A::toggle_spin: return "spin after release";
    case A::cycle_frame: return "axis frame";
    case A::toggle_axis_snap: return "axis snap";
    case A::toggle_overlay: return "overlay";
    case A::toggle_panels: return "panels";
    case A::toggle_help: return "help";
    case A::toggle_shading: return "shading";
    case A::cycle_camera: return "camera";
    case A::toggle_camera_angle: return "view";
    default: return "";
  }
}

std::string Viewer::action_state(ViewerAction action) const {
  using A = ViewerAction;
  const TrackballSettings& s = trackball_.settings();
  char buf[48];
  switch (action) {
    case A::cycle_mode:
      if (s.mode != DragMode::turntable) return name_of(s.mode);
      return std::string("turntable, up ") + name_of(s.up_axis) + (s.clamp_elevation ? ", clamped" : "");
    case A::cycle_angle_rule: return angle_rule_label(s);
    case A::cycle_surface:
      return s.surface == ProjectionSurface::sphere ? "sphere"
             : s.surface == ProjectionSurface::bell ? "bell"
                                                    : "arcball";
    case A::toggle_ellipse: return s.ball == BallShape::circle ? "circle" : "ellipse";
    case A::toggle_spin:
      if (!s.spin) return "off";
      if (s.spin_half_life_s <= 0.0f) return "on, constant";
      std::snprintf(buf, sizeof buf, "on, half-life %.2g s", s.spin_half_life_s);
      return buf;
    case A::cycle_frame: return s.frame == RotationFrame::world ? "world" : "object";
    case A::toggle_axis_snap:
      if (s.snap_deg <= 0.0f) return "off";
      std::snprintf(buf, sizeof buf, "%.3g\xC2\xB0", s.snap_deg);
      return buf;
    case A::toggle_overlay: return settings_.show_overlay ? "on" : "off";
    case A::toggle_panels: return settings_.show_panels ? "shown" : "hidden (Tab shows them)";
    case A::toggle_help: return settings_.show_help ? "shown" : "";
    case A::toggle_shading: return settings_.shading == Shading::pbr ? "PBR" : "flat";
    case A::toggle_camera_angle: return name_of(settings_.camera_angle);
    case A::cycle_camera: {
      const CameraSummary* camera = active_file_camera();
      if (!camera) return "framing";
      const std::string name =
          camera->name.empty() ? "camera " + std::to_string(camera_state_.file_camera) : camera->name;
      return name + " (" + camera->type + ")";
    }
    default: return "";
  }
}

std::string Viewer::mode_line() const {
  using A = ViewerAction;
  const TrackballSettings& s = trackball_.settings();
  const char* dot = " \xC2\xB7 ";  // U+00B7 middle dot, in ImGui's default font
  std::string line = action_state(A::cycle_mode) + dot + action_state(A::cycle_surface) + dot + name_of(s.angle);
  if (s.ball == BallShape::ellipse) line += std::string(dot) + "ellipse";
  char buf[48];
  if (!s.spin)
    line += std::string(dot) + "no spin";
  else if (s.spin_half_life_s <= 0.0f)
    line += std::string(dot) + "spin constant";
  else {
    std::snprintf(buf, sizeof buf, "%sspin %.2g s", dot, s.spin_half_life_s);
    line += buf;
  }
  if (s.snap_deg > 0.0f) {
    std::snprintf(buf, sizeof buf, "%ssnap %.3g\xC2\xB0", dot, s.snap_deg);
    line += buf;
  } else {
    line += std::string(dot) + "no snap";
  }
  line += std::string(dot) + action_state(A::cycle_frame);
  if (settings_.orbit_camera) line += std::string(dot) + "orbit camera";
  return line;
}

}  // namespace qv
