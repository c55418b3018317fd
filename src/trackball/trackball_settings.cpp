#include "trackball/trackball_settings.h"

#include "trackball/settings_fields.h"

namespace qv {

Expected<void> validate(const TrackballSettings& s) {
  // The ranges are the settings table's (settings_fields.h): the one place a setting's range is written.
  const SettingValues values{s};
  for (const SettingField& field : setting_fields()) {
    if (!field.kOfTrackball) continue;
    if (Expected<void> ok = check_setting(field, field.get(values)); !ok) return ok;
  }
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

}  // namespace qv
