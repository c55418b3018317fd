#include "trackball/trackball.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

#include "trackball/axis_snap.h"
#include "trackball/canonical_orientations.h"
#include "trackball/drag_rotation.h"
#include "trackball/projection_surface.h"
#include "trackball/spin.h"
#include "trackball/turntable.h"

namespace qv {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

float radians(float deg) { return deg * static_cast<float>(kTwoPi / 360.0); }

// Renormalise with sqrt on every change: mat4_cast of a non-unit quaternion is not a rotation, and float
// increments drift by ~6e-4 over 10^6 events without it.
glm::quat unit(const glm::quat& q) {
  const float len = std::sqrt(glm::dot(q, q));
  if (!(len > 0.0f) || !std::isfinite(len)) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  return q * (1.0f / len);
}

// The frame rule: world applies the rotation last, object applies it first.
glm::quat compose(const glm::quat& delta, const glm::quat& base, RotationFrame frame) {
  return unit(frame == RotationFrame::world ? delta * base : base * delta);
}

bool same(const glm::quat& a, const glm::quat& b) { return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z; }

double smoothstep(double s) { return s * s * (3.0 - 2.0 * s); }

}  // namespace

Trackball::Trackball() : Trackball(TrackballSettings{}) {}

Trackball::Trackball(const TrackballSettings& settings) : settings_(with_surface_rules(settings)) {
  assert(validate(settings).has_value());
  undo_.reserve(kMaxUndo);
  redo_.reserve(kMaxUndo);
  update_ball();
}

// --- Configuration ---

void Trackball::set_settings(const TrackballSettings& settings) {
  assert(validate(settings).has_value());
  settings_ = with_surface_rules(settings);
  update_ball();
}

void Trackball::set_viewport(glm::vec2 window_size) {
  window_size_ = window_size;
  has_viewport_ =
      std::isfinite(window_size.x) && std::isfinite(window_size.y) && window_size.x > 0.0f && window_size.y > 0.0f;
  update_ball();
}

void Trackball::set_ball_center(glm::vec2 px) {
  custom_center_ = true;
  center_px_ = px;
  update_ball();
}

void Trackball::use_window_center() {
  custom_center_ = false;
  update_ball();
}

void Trackball::set_camera_rotation(const glm::quat& world_from_camera) {
  world_from_camera_ = unit(world_from_camera);
}

void Trackball::update_ball() {
  // A minimised (0x0) window keeps the last real ball, so a drag in flight stays finite.
  if (!has_viewport_) return;
  ball_ =
      ball_geometry(window_size_, settings_.ball, settings_.radius_fraction, custom_center_ ? &center_px_ : nullptr);
}

// --- Geometry ---

glm::vec3 Trackball::surface_point(glm::vec2 px) const {
  return project_to_surface(settings_.surface, window_to_ball(px, ball_), 1.0f);
}

glm::vec3 Trackball::camera_to_frame(glm::vec3 v, const glm::quat& base, RotationFrame frame,
                                     bool back_transform) const {
  if (!back_transform) return v;  // the teaching mistake: camera coordinates taken as the frame's
  const glm::vec3 w = world_from_camera_ * v;
  return frame == RotationFrame::world ? w : glm::conjugate(base) * w;
}

glm::vec3 Trackball::frame_to_camera(glm::vec3 v, const glm::quat& base, RotationFrame frame) const {
  const glm::vec3 w = frame == RotationFrame::world ? v : base * v;
  return glm::conjugate(world_from_camera_) * w;
}

// The rotation for p0 -> p1 (camera space) expressed in the frame's coordinates, locked to an exact
// coordinate axis by the Shift constraint or by axis snapping.
glm::quat Trackball::drag_delta(glm::vec3 p0, glm::vec3 p1, const glm::quat& base, bool back_transform) {
  const RotationFrame frame = settings_.frame;
  const ArcAngle rule = effective_arc_angle(settings_);
  const float factor = arc_angle_factor(rule) * settings_.gain;
  locked_ = false;

  auto about = [&](glm::vec3 axis_frame) {
    const glm::vec3 axis_camera = frame_to_camera(axis_frame, base, frame);
    locked_ = true;
    locked_axis_ = axis_frame;
    locked_axis_camera_ = axis_camera;
    return glm::angleAxis(angle_about_axis(p0, p1, axis_camera) * factor, axis_frame);
  };
  if (constrained_) return about(constraint_axis_);

  const glm::quat d_camera = drag_rotation(p0, p1, rule, settings_.gain);
  const glm::vec3 v = camera_to_frame(glm::vec3(d_camera.x, d_camera.y, d_camera.z), base, frame, back_transform);
  const float s = glm::length(v);
  glm::vec3 snapped;
  if (settings_.snap_deg > 0.0f && s > 1e-7f && snap_axis(v / s, radians(settings_.snap_deg), &snapped)) {
    return about(snapped);
  }
  return glm::quat(d_camera.w, v.x, v.y, v.z);
}

// --- Pointer events ---

bool Trackball::press(glm::vec2 px, PressOptions options, double t_s) {
  if (!has_viewport_) return false;
  if (dragging_) end_drag();
  stop_motion();
  dragging_ = true;
  q_press_ = q_;
  p_press_ = surface_point(px);
  p_from_ = p_now_ = p_press_;
  last_px_ = px;
  locked_ = false;
  constrained_ = options.constrain_to_axis && settings_.mode != DragMode::turntable;  // its axes are fixed
  if (constrained_) {
    const glm::vec3 axes[3] = {frame_to_camera({1, 0, 0}, q_press_, settings_.frame),
                               frame_to_camera({0, 1, 0}, q_press_, settings_.frame),
                               frame_to_camera({0, 0, 1}, q_press_, settings_.frame)};
    const int nearest = constraint_axis_nearest(p_press_, axes);
    constraint_axis_ = glm::vec3(0.0f);
    constraint_axis_[nearest] = 1.0f;
    locked_ = true;
    locked_axis_ = constraint_axis_;
    locked_axis_camera_ = axes[nearest];
  }
  turntable_yaw_rad_ = turntable_pitch_rad_ = 0.0f;
  turntable_elevation0_rad_ = turntable_elevation_rad(q_, world_from_camera_, settings_.up_axis);
  history_.clear();
  history_.add(t_s, q_);
  reference_ = q_;
  reference_valid_ = settings_.skip_back_transform;
  return false;
}

bool Trackball::move(glm::vec2 px, double t_s) {
  if (!dragging_) return false;
  const glm::quat before = q_;
  if (settings_.mode == DragMode::turntable) {
    turntable_move(px);
    history_.add(t_s, q_);
    return !same(before, q_);
  }
  last_px_ = px;
  const glm::vec3 p = surface_point(px);
  const bool skip = settings_.skip_back_transform;
  // With the back-transform skipped, the right rotation is followed alongside (first, so that the lock
  // state the overlay shows is the one of the orientation actually used).
  if (settings_.mode == DragMode::absolute) {
    // Path independent: only the press point and the current point matter.
    if (skip) reference_ = compose(drag_delta(p_press_, p, q_press_, true), q_press_, settings_.frame);
    q_ = compose(drag_delta(p_press_, p, q_press_, !skip), q_press_, settings_.frame);
    p_from_ = p_press_;
  } else {
    if (skip) reference_ = compose(drag_delta(p_now_, p, reference_, true), reference_, settings_.frame);
    q_ = compose(drag_delta(p_now_, p, q_, !skip), q_, settings_.frame);
    p_from_ = p_now_;
  }
  reference_valid_ = skip;
  p_now_ = p;
  history_.add(t_s, q_);
  return !same(before, q_);
}

// The pointer's motion in ball radii (y up) turns the accumulated yaw and pitch; the elevation stays within
// [-90, 90] degrees when clamped (or, pressed outside it, moves only back towards it).
void Trackball::turntable_move(glm::vec2 px) {
  const glm::vec2 d = window_to_ball(px, ball_) - window_to_ball(last_px_, ball_);
  last_px_ = px;
  const float k = kTurntableRadPerRadius * settings_.gain;
  turntable_yaw_rad_ += d.x * k;
  const float e0 = turntable_elevation0_rad_;
  float e = e0 + turntable_pitch_rad_ - d.y * k;  // dragging up tips the top away from the viewer
  if (settings_.clamp_elevation) {
    const float quarter = kTurntableRadPerRadius;
    const float now = e0 + turntable_pitch_rad_;
    e = std::clamp(e, std::min(-quarter, now), std::max(quarter, now));
  }
  turntable_pitch_rad_ = e - e0;
  p_from_ = p_now_ = surface_point(px);
  q_ = unit(
      turntable_rotation(q_press_, world_from_camera_, settings_.up_axis, turntable_yaw_rad_, turntable_pitch_rad_));
}

bool Trackball::release(glm::vec2 px, double t_s) {
  if (!dragging_) return false;
  const bool changed = px != last_px_ ? move(px, t_s) : false;
  const bool turntable = settings_.mode == DragMode::turntable;
  const RotationFrame frame = turntable ? RotationFrame::object : settings_.frame;
  const bool moved_recently = history_.newest_time_s() >= t_s - kFlickRecentS;
  AngularVelocity w = history_.velocity(t_s, kSpinWindowS, frame);
  if (turntable) {  // the table keeps turning about the up axis; a spin about any other axis would roll
    const glm::vec3 up = up_vector(settings_.up_axis);
    const float along = glm::dot(w.axis, up);
    w.axis = along < 0.0f ? -up : up;
    w.speed_rad_s *= std::fabs(along);
  }
  const bool was_locked = locked_;
  const glm::vec3 locked_axis = locked_axis_;
  end_drag();

  const double max_rad_s = radians(settings_.max_spin_deg_s);
  const double end_rad_s = spin_end_speed_rad_s(std::max(ball_.radius_px.x, ball_.radius_px.y));
  const double flick_rad_s = std::max(end_rad_s, double(radians(settings_.flick_min_deg_s)));
  if (settings_.spin && moved_recently && w.speed_rad_s > flick_rad_s && max_rad_s > 0.0) {
    spinning_ = true;
    spin_frame_ = frame;
    // A locked drag spins about its exact axis (the measured one carries rounding).
    spin_axis_ = was_locked ? (glm::dot(w.axis, locked_axis) < 0.0f ? -locked_axis : locked_axis) : w.axis;
    spin_omega0_rad_s_ = std::min(w.speed_rad_s, max_rad_s);
    spin_half_life_s_ = settings_.spin_half_life_s;
    spin_t0_s_ = t_s;
    spin_last_dt_s_ = 0.0;
    spin_stop_after_s_ = spin_stop_time_s(spin_omega0_rad_s_, spin_half_life_s_, end_rad_s);
    spin_q0_ = q_;
  }
  return changed;
}

bool Trackball::cancel() {
  if (dragging_) {
    const bool changed = !same(q_, q_press_);
    q_ = q_press_;  // bit for bit: the press orientation was stored, not recomputed
    reference_valid_ = false;
    dragging_ = false;
    locked_ = false;
    history_.clear();
    return changed;
  }
  stop_motion();
  return false;
}

void Trackball::end_drag() {
  dragging_ = false;
  locked_ = false;
  if (!same(q_, q_press_)) push_undo(q_press_);
  history_.clear();
}

void Trackball::stop_motion() {
  spinning_ = false;
  animating_ = false;
  reference_valid_ = false;  // whatever moves the orientation next, the last drag's comparison is over
}

// --- Time ---

bool Trackball::update(double t_s) {
  const glm::quat before = q_;
  if (spinning_) {
    reference_valid_ = false;
    double dt = t_s - spin_t0_s_;
    if (dt >= spin_stop_after_s_) {
      dt = spin_stop_after_s_;
      spinning_ = false;
    }
    dt = std::max(dt, 0.0);
    spin_last_dt_s_ = dt;
    // Reduce modulo a whole turn of the quaternion (4 pi) in double, so a long spin keeps float precision.
    const double angle = std::fmod(spin_angle_rad(spin_omega0_rad_s_, spin_half_life_s_, dt), 2.0 * kTwoPi);
    q_ = compose(glm::angleAxis(static_cast<float>(angle), spin_axis_), spin_q0_, spin_frame_);
  }
  if (animating_) {
    const double s = snap_duration_s_ > 0.0 ? (t_s - snap_t0_s_) / snap_duration_s_ : 1.0;
    if (s >= 1.0) {
      q_ = snap_to_;  // exactly canonical at the end
      animating_ = false;
    } else {
      q_ = unit(glm::slerp(snap_from_, snap_to_, static_cast<float>(smoothstep(std::max(s, 0.0)))));
    }
  }
  return !same(before, q_);
}

double Trackball::spin_speed_rad_s() const {
  if (!spinning_) return 0.0;
  return qv::spin_speed_rad_s(spin_omega0_rad_s_, spin_half_life_s_, spin_last_dt_s_);
}

// --- Orientation ---

void Trackball::set_orientation(const glm::quat& q) {
  dragging_ = false;
  locked_ = false;
  stop_motion();
  q_ = unit(q);
}

bool Trackball::turn_to(const glm::quat& q) {
  if (dragging_) cancel();
  if (animating_) q_ = snap_to_;
  stop_motion();
  const glm::quat target = unit(q);
  if (same(target, q_) || same(-target, q_)) return false;
  push_undo(q_);
  q_ = target;
  return true;
}

void Trackball::push_undo(const glm::quat& before) {
  if (undo_.size() == kMaxUndo) undo_.erase(undo_.begin());
  undo_.push_back(before);
  redo_.clear();
}

void Trackball::reset() {
  if (dragging_) cancel();
  stop_motion();
  const glm::quat identity(1.0f, 0.0f, 0.0f, 0.0f);
  if (same(q_, identity)) return;
  push_undo(q_);
  q_ = identity;
}

bool Trackball::undo() {
  if (dragging_) cancel();
  if (animating_) q_ = snap_to_;  // undo the whole snap, not half of it
  stop_motion();
  if (undo_.empty()) return false;
  redo_.push_back(q_);
  q_ = undo_.back();
  undo_.pop_back();
  return true;
}

bool Trackball::redo() {
  if (dragging_) cancel();
  if (animating_) q_ = snap_to_;
  stop_motion();
  if (redo_.empty()) return false;
  undo_.push_back(q_);
  q_ = redo_.back();
  redo_.pop_back();
  return true;
}

void Trackball::snap_to_nearest_canonical(double t_s) {
  settle();
  animate_to(nearest_canonical_orientation(q_), t_s);
}

void Trackball::turn_upright(double t_s) {
  settle();
  animate_to(unit(upright_orientation(q_, world_from_camera_, settings_.up_axis)), t_s);
}

// Before a new animation: a drag ends (its undo step kept), an animation jumps to its end, spin stops.
void Trackball::settle() {
  if (dragging_) end_drag();
  if (animating_) q_ = snap_to_;
  stop_motion();
}

void Trackball::animate_to(const glm::quat& target, double t_s) {
  if (same(target, q_) || same(-target, q_)) return;
  push_undo(q_);
  snap_from_ = q_;
  snap_to_ = target;
  snap_t0_s_ = t_s;
  snap_duration_s_ = settings_.snap_duration_s;
  animating_ = true;
  if (snap_duration_s_ <= 0.0) update(t_s);
}

DragOverlay Trackball::drag_overlay() const {
  DragOverlay overlay;
  overlay.active = dragging_;
  if (!dragging_) return overlay;
  // Overlay points on the unit ball: Bell's sheet points are scaled onto the sphere for drawing.
  overlay.from = glm::normalize(p_from_);
  overlay.to = glm::normalize(p_now_);
  overlay.axis_locked = locked_;
  overlay.constrained = constrained_;
  overlay.axis_camera = locked_axis_camera_;
  return overlay;
}

}  // namespace qv
