// trackball_settings.h: every option of the virtual trackball, with defaults that mean something, and the
// names the event script, STATE.json and the UI use for the choices. Each field is also a row of the
// settings table (settings_fields.h: its script name, range and description). Angles at this edge are in
// degrees and times in seconds (names say so); the Trackball converts to radians inside.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "error/error.h"
#include "trackball/drag_rotation.h"
#include "trackball/projection_surface.h"
#include "trackball/turntable.h"

namespace qv {

// absolute: rotation(p_press -> p_now) * q_press, path independent.
// incremental: rotation(p_prev -> p_now) accumulated event by event, path dependent.
// turntable: no ball; horizontal motion about the model's up axis, vertical about the camera's x axis
// (turntable.h), never rolling.
enum class DragMode { absolute, incremental, turntable };

// circle: one radius, a fraction of the shorter window side, so equal drags give equal angles in every
// direction. ellipse: x and y normalised by the width and height separately (the lecture's (G. Zachmann, "Rotationen",
// Computer-Graphik I, University of Bremen) figure).
enum class BallShape { circle, ellipse };

// Where the camera-space drag axis is applied, and whose coordinate axes snapping uses.
// world: the drag rotation is applied last, q = R * q (axes fixed to the scene).
// object: it is applied first, q = q * R' with the axis mapped into the model's own frame.
// The two give the same orientation unless an axis is snapped or constrained.
enum class RotationFrame { world, object };

struct TrackballSettings {
  DragMode mode = DragMode::absolute;
  ArcAngle angle = ArcAngle::single;
  ProjectionSurface surface = ProjectionSurface::bell;
  BallShape ball = BallShape::circle;
  float radius_fraction = 0.8f;   // ball radius / half the shorter window side (ellipse: each half side)
  float gain = 1.0f;              // multiplies the drag angle
  bool spin = true;               // keep turning after a flick
  float spin_half_life_s = 0.5f;  // the spin's speed halves every this many seconds; 0 = constant spin
  float max_spin_deg_s = 720.0f;  // spin speed clamp
  float snap_deg = 0.0f;          // lock the drag axis to a coordinate axis within this angle; 0 = off
  RotationFrame frame = RotationFrame::world;
  float snap_duration_s = 0.25f;  // the slerp to the nearest canonical orientation; 0 = instant
  // Teaching, wrong on purpose: the drag axis, born in camera space, is used as if it were already in the
  // frame's coordinates (the lecture's warning: it must be turned back into world or object coordinates).
  // In the object frame the model then turns about the wrong axis; the Trackball follows the right one
  // alongside (Trackball::back_transformed_reference).
  bool skip_back_transform = false;

  // --- Turntable (DragMode::turntable) and inertia ---
  UpAxis up_axis = UpAxis::y;   // the model's axis that stays vertical on screen (also the upright action's)
  bool clamp_elevation = true;  // the up axis stops pointing at or away from the viewer (no going over the top)
  // A release turning slower than this (over the last 0.1 s) does not spin; 0 = any motion in the last
  // 0.05 s fast enough to be seen. 90 deg/s: 100 px in 0.25 s on a 262 px ball does not spin, 100 px in
  // 0.13 s does (tried in the real window, docs/viewer.md).
  float flick_min_deg_s = 90.0f;
};

// The lecture's (G. Zachmann, "Rotationen", Computer-Graphik I, University of Bremen) trackball: the plain
// sphere z = sqrt(1 - x² - y²), the single arc angle, absolute drags (its "Variante 1"), no spin, no
// snapping; the other fields at their defaults.
TrackballSettings lecture_trackball_settings();

// Nothing when every field is usable, otherwise a bad_input error naming the first bad field and its range.
Expected<void> validate(const TrackballSettings& settings);

// Names as written in event scripts and STATE.json (the settings table, settings_fields.h, reads them).
const char* name_of(DragMode mode);              // "absolute", "incremental", "turntable"
const char* name_of(ArcAngle angle);             // "single", "doubled"
const char* name_of(ProjectionSurface surface);  // "sphere", "bell", "arcball"
const char* name_of(BallShape ball);             // "circle", "ellipse"
const char* name_of(RotationFrame frame);        // "world", "object"
const char* name_of(UpAxis up);                  // "y", "z"
std::optional<DragMode> parse_drag_mode(std::string_view name);

// The angle rule actually used: the arcball surface always uses Shoemake's doubled angle.
inline ArcAngle effective_arc_angle(const TrackballSettings& s) {
  return s.surface == ProjectionSurface::arcball ? ArcAngle::doubled : s.angle;
}

// The settings as the trackball keeps them: `angle` set to the rule actually used, so STATE.json, a
// recorded "set" line, the status line and the panel all read the one value (the arcball's is doubled).
TrackballSettings with_surface_rules(TrackballSettings s);

// The angle rule as the status line, the key's flash and the Trackball panel show it: "single",
// "doubled", or "doubled (arcball)" when the surface forces it.
const char* angle_rule_label(const TrackballSettings& s);

}  // namespace qv
