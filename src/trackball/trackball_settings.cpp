#include "trackball/trackball_settings.h"

#include <cmath>

namespace qv {
namespace {

bool in_range(float v, float lo, float hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

Expected<void> validate(const TrackballSettings& s) {
  const auto refuse = [](const char* why) { return fail(ErrorKind::bad_input, why); };
  if (!in_range(s.radius_fraction, 0.05f, 10.0f)) return refuse("radius_fraction must be in [0.05, 10]");
  if (!in_range(s.gain, 0.01f, 100.0f)) return refuse("gain must be in [0.01, 100]");
  if (!in_range(s.spin_half_life_s, 0.0f, 3600.0f)) return refuse("half_life_s must be in [0, 3600] seconds");
  if (!in_range(s.max_spin_deg_s, 0.0f, 100000.0f)) return refuse("max_spin_deg_s must be in [0, 100000]");
  if (!in_range(s.snap_deg, 0.0f, 45.0f)) return refuse("snap_deg must be in [0, 45] degrees");
  if (!in_range(s.snap_duration_s, 0.0f, 60.0f)) return refuse("snap_duration_s must be in [0, 60] seconds");
  if (!in_range(s.flick_min_deg_s, 0.0f, 100000.0f)) return refuse("flick_min_deg_s must be in [0, 100000]");
  return {};
}

TrackballSettings lecture_trackball_settings() {
  TrackballSettings s;
  s.surface = ProjectionSurface::sphere;
  s.angle = ArcAngle::single;
  s.mode = DragMode::absolute;
  s.spin = false;
  s.snap_deg = 0.0f;
  return s;
}

TrackballSettings with_surface_rules(TrackballSettings s) {
  s.angle = effective_arc_angle(s);
  return s;
}

const char* angle_rule_label(const TrackballSettings& s) {
  if (s.surface == ProjectionSurface::arcball) return "doubled (arcball)";
  return name_of(s.angle);
}

const char* name_of(DragMode mode) {
  switch (mode) {
    case DragMode::absolute: return "absolute";
    case DragMode::incremental: return "incremental";
    case DragMode::turntable: return "turntable";
  }
  return "absolute";
}
const char* name_of(ArcAngle angle) { return angle == ArcAngle::single ? "single" : "doubled"; }
const char* name_of(ProjectionSurface surface) {
  switch (surface) {
    case ProjectionSurface::sphere: return "sphere";
    case ProjectionSurface::bell: return "bell";
    case ProjectionSurface::arcball: return "arcball";
  }
  return "bell";
}
const char* name_of(BallShape ball) { return ball == BallShape::circle ? "circle" : "ellipse"; }
const char* name_of(RotationFrame frame) { return frame == RotationFrame::world ? "world" : "object"; }
const char* name_of(UpAxis up) { return up == UpAxis::y ? "y" : "z"; }

std::optional<DragMode> parse_drag_mode(std::string_view name) {
  if (name == "absolute") return DragMode::absolute;
  if (name == "incremental") return DragMode::incremental;
  if (name == "turntable") return DragMode::turntable;
  return std::nullopt;
}
std::optional<ArcAngle> parse_arc_angle(std::string_view name) {
  if (name == "single") return ArcAngle::single;
  if (name == "doubled") return ArcAngle::doubled;
  return std::nullopt;
}
std::optional<ProjectionSurface> parse_projection_surface(std::string_view name) {
  if (name == "sphere") return ProjectionSurface::sphere;
  if (name == "bell") return ProjectionSurface::bell;
  if (name == "arcball") return ProjectionSurface::arcball;
  return std::nullopt;
}
std::optional<BallShape> parse_ball_shape(std::string_view name) {
  if (name == "circle") return BallShape::circle;
  if (name == "ellipse") return BallShape::ellipse;
  return std::nullopt;
}
std::optional<RotationFrame> parse_rotation_frame(std::string_view name) {
  if (name == "world") return RotationFrame::world;
  if (name == "object") return RotationFrame::object;
  return std::nullopt;
}

}  // namespace qv

namespace qv {

std::optional<UpAxis> parse_up_axis(std::string_view name) {
  if (name == "y") return UpAxis::y;
  if (name == "z") return UpAxis::z;
  return std::nullopt;
}

}  // namespace qv
