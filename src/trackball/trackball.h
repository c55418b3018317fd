// trackball.h: the virtual trackball. Pointer events in (window units: origin top-left, y down; times in
// seconds on any monotonic clock), a unit quaternion out (object-to-world orientation, renormalised with
// sqrt on every change). Each event and update() returns whether the orientation changed.
//
// The drag axis is born in camera space (x right, y up, z towards the viewer); the camera's orientation in
// the world is set_camera_rotation() (identity by default). Settings choose absolute or incremental drags,
// the single or doubled (Shoemake) angle, the sphere, Bell's sheet or Shoemake's arcball, axis snapping in
// the world or object frame, and spin after a flick. No GL, no window: every behaviour is testable headless.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "trackball/ball_geometry.h"
#include "trackball/motion_history.h"
#include "trackball/trackball_settings.h"

namespace qv {

// What an overlay draws during a drag. Points are on the ball in ball coordinates (camera space, unit
// radius; ball_to_window() maps x, y to pixels).
struct DragOverlay {
  bool active = false;
  glm::vec3 from{0.0f, 0.0f, 1.0f};         // the press point (absolute) or the previous point (incremental)
  glm::vec3 to{0.0f, 0.0f, 1.0f};           // the current point
  bool axis_locked = false;                 // Shift constraint or snapped axis in effect
  bool constrained = false;                 // the lock is Shift's constraint (for the whole drag)
  glm::vec3 axis_camera{0.0f, 0.0f, 1.0f};  // the locked axis in camera space (unit)
};

// How a press starts a drag (the host maps its modifiers onto these: Shift constrains).
struct PressOptions {
  bool constrain_to_axis = false;  // the whole drag turns about the frame's coordinate axis nearest the press
};

class Trackball {
 public:
  // A release is a flick only when the pointer moved within this long before it (a person who stops and
  // then lets go means "stop here")...
  static constexpr double kFlickRecentS = 0.05;
  // ... and its speed, measured over this long before release, is above settings().flick_min_deg_s.
  static constexpr double kSpinWindowS = 0.1;
  static constexpr std::size_t kMaxUndo = 256;

  Trackball();
  explicit Trackball(const TrackballSettings& settings);

  // --- Configuration ---
  void set_settings(const TrackballSettings& settings);  // precondition: validate(settings) succeeds
  const TrackballSettings& settings() const { return settings_; }
  // Window size in window units. Until it is positive and finite, presses are ignored.
  void set_viewport(glm::vec2 window_size);
  glm::vec2 viewport() const { return window_size_; }
  // Centre the ball on px (e.g. the projected model centre) instead of the window centre.
  void set_ball_center(glm::vec2 px);
  void use_window_center();
  const BallGeometry& ball() const { return ball_; }
  // The camera's orientation in the world (rotates camera-space axes into world space); unit.
  void set_camera_rotation(const glm::quat& world_from_camera);
  glm::quat camera_rotation() const { return world_from_camera_; }

  // --- Pointer events ---
  // A press stops any spin or snap animation where it is; constrain_to_axis constrains the whole drag to
  // the frame's coordinate axis whose great circle passes nearest the press point (Shoemake's constraint
  // axes).
  bool press(glm::vec2 px, PressOptions options, double t_s);
  bool move(glm::vec2 px, double t_s);  // ignored unless dragging (hover)
  // Ends the drag (one undo step) and, if spin is on and the release is a flick (the pointer moved in the
  // last kFlickRecentS, the angular speed over kSpinWindowS is above flick_min_deg_s and moves the ball's
  // rim at least kSpinEndRimPxS), starts spinning at that velocity (clamped to max_spin_deg_s). The
  // spin ends when its rim speed falls below kSpinEndRimPxS (spin.h).
  bool release(glm::vec2 px, double t_s);
  // Esc: during a drag, restores the press orientation bit for bit; otherwise stops spin and snapping.
  bool cancel();

  // Advances spin and the snap animation to t_s (closed forms of time: frame-rate independent).
  bool update(double t_s);

  // --- Orientation ---
  glm::quat orientation() const { return q_; }
  void set_orientation(const glm::quat& q);  // normalised; stops drag, spin and animation; no undo step
  // The same as one undo step (a view key, a typed value, "go to"); false when q is the orientation already.
  bool turn_to(const glm::quat& q);
  void reset();  // to the identity, as one undo step
  bool undo();   // whole drags, resets and snaps; false when nothing to undo
  bool redo();
  std::size_t undo_depth() const { return undo_.size(); }
  std::size_t redo_depth() const { return redo_.size(); }
  // Slerps to the nearest of the 24 axis-aligned orientations over snap_duration_s (one undo step); the
  // end orientation is exactly that canonical one.
  void snap_to_nearest_canonical(double t_s);
  // Slerps, the same way, to the nearest orientation whose up axis (settings().up_axis) is vertical on
  // screen: upright_orientation() of turntable.h, one undo step.
  void turn_upright(double t_s);

  // --- State for overlays and STATE.json ---
  bool dragging() const { return dragging_; }
  bool spinning() const { return spinning_; }
  bool snapping() const { return animating_; }
  RotationFrame spin_frame() const { return spin_frame_; }
  glm::vec3 spin_axis() const { return spin_axis_; }  // unit, in spin_frame() coordinates
  double spin_speed_rad_s() const;                    // at the last update() (0 when not spinning)
  DragOverlay drag_overlay() const;
  // With skip_back_transform on: the orientation the last drag would have given with the drag axis
  // turned back from camera space into the frame (the right one), from its press until anything else
  // moves the orientation; otherwise nothing.
  std::optional<glm::quat> back_transformed_reference() const {
    if (!reference_valid_ || !settings_.skip_back_transform) return std::nullopt;
    return reference_;
  }

 private:
  glm::vec3 surface_point(glm::vec2 px) const;
  glm::vec3 camera_to_frame(glm::vec3 v, const glm::quat& base, RotationFrame frame, bool back_transform) const;
  glm::vec3 frame_to_camera(glm::vec3 v, const glm::quat& base, RotationFrame frame) const;
  glm::quat drag_delta(glm::vec3 p0, glm::vec3 p1, const glm::quat& base, bool back_transform);
  void update_ball();
  void end_drag();
  void stop_motion();
  void push_undo(const glm::quat& before);
  void settle();
  void animate_to(const glm::quat& target, double t_s);
  void turntable_move(glm::vec2 px);

  TrackballSettings settings_;
  glm::vec2 window_size_{0.0f};
  bool has_viewport_ = false;
  bool custom_center_ = false;
  glm::vec2 center_px_{0.0f};
  BallGeometry ball_;
  glm::quat world_from_camera_{1.0f, 0.0f, 0.0f, 0.0f};

  glm::quat q_{1.0f, 0.0f, 0.0f, 0.0f};

  // Drag
  bool dragging_ = false;
  glm::quat q_press_{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 p_press_{0.0f, 0.0f, 1.0f};
  glm::vec3 p_from_{0.0f, 0.0f, 1.0f};  // overlay arc start
  glm::vec3 p_now_{0.0f, 0.0f, 1.0f};
  glm::vec2 last_px_{0.0f};
  bool constrained_ = false;
  glm::vec3 constraint_axis_{1.0f, 0.0f, 0.0f};  // frame coordinates, exact
  bool locked_ = false;                          // last move used an exact coordinate axis
  glm::vec3 locked_axis_{1.0f, 0.0f, 0.0f};      // frame coordinates
  glm::vec3 locked_axis_camera_{1.0f, 0.0f, 0.0f};
  MotionHistory history_;
  // Turntable drag: the turns so far about the up axis and the camera's x axis, and the press elevation.
  float turntable_yaw_rad_ = 0.0f;
  float turntable_pitch_rad_ = 0.0f;
  float turntable_elevation0_rad_ = 0.0f;
  glm::quat reference_{1.0f, 0.0f, 0.0f, 0.0f};  // the drag done right (skip_back_transform)
  bool reference_valid_ = false;

  // Spin: q = R(axis, angle(t - t0)) * q0 (world) or q0 * R (object)
  bool spinning_ = false;
  RotationFrame spin_frame_ = RotationFrame::world;
  glm::vec3 spin_axis_{0.0f, 1.0f, 0.0f};
  double spin_omega0_rad_s_ = 0.0;
  double spin_half_life_s_ = 0.0;
  double spin_t0_s_ = 0.0;
  double spin_stop_after_s_ = 0.0;
  double spin_last_dt_s_ = 0.0;
  glm::quat spin_q0_{1.0f, 0.0f, 0.0f, 0.0f};

  // Snap to canonical: slerp from -> to over snap_duration_s
  bool animating_ = false;
  glm::quat snap_from_{1.0f, 0.0f, 0.0f, 0.0f};
  glm::quat snap_to_{1.0f, 0.0f, 0.0f, 0.0f};
  double snap_t0_s_ = 0.0;
  double snap_duration_s_ = 0.0;

  std::vector<glm::quat> undo_;
  std::vector<glm::quat> redo_;
};

}  // namespace qv
