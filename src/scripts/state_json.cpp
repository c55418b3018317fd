#include "scripts/state_json.h"

#include <glm/gtc/quaternion.hpp>

#include "fileio/atomic_file.h"
#include "report/rotation_report.h"
#include "scripts/settings_lines.h"

namespace qv {
namespace {

void vec2(JsonWriter& json, const char* key, glm::vec2 v) {
  const double values[2] = {v.x, v.y};
  json.key(key).numbers(values, 2);
}

void vec3(JsonWriter& json, const char* key, glm::dvec3 v) {
  const double values[3] = {v.x, v.y, v.z};
  json.key(key).numbers(values, 3);
}

void write_orientation(JsonWriter& json, const glm::quat& q) {
  json.key("orientation").begin_object();
  write_rotation_report(json, glm::dquat(q));  // the keys of `quatview rotation convert --json`
  json.end_object();
}

}  // namespace

void rect(JsonWriter& json, const char* key, const ScreenRect& r) {
  const double values[4] = {r.x, r.y, r.w, r.h};
  json.key(key).numbers(values, 4);
}

void write_layout(JsonWriter& json, const LayoutReport& layout) {
  json.key("layout").begin_object();
  vec2(json, "window", layout.window);
  rect(json, "viewport", layout.viewport);
  json.key("panels").begin_array();
  for (const PanelReport& p : layout.panels) {
    json.begin_object();
    json.key("name").value(p.name);
    rect(json, "rect", p.rect);
    json.key("open").value(p.open);
    json.end_object();
  }
  json.end_array();
  json.end_object();
}

static void write_times(JsonWriter& json, const char* name, const FrameReport::Times& t, bool with_p95,
                        const char* unit) {
  json.key(name).begin_object();
  json.key("count").value(t.count);
  json.key(std::string("p50") + unit).value(t.p50_ms);
  if (with_p95) json.key(std::string("p95") + unit).value(t.p95_ms);
  json.key(std::string("max") + unit).value(t.max_ms);
  json.end_object();
}

static void write_frames(JsonWriter& json, const FrameReport& frames) {
  json.key("frames").begin_object();
  json.key("drawn").value(frames.drawn);
  write_times(json, "interactive", frames.interactive, true, "_ms");
  write_times(json, "still", frames.still, false, "_ms");
  write_times(json, "still_after_input_ms", frames.still_after_input, false, "");
  write_times(json, "input_wait_ms", frames.input_wait, false, "");
  json.end_object();
}

void write_trackball_state(JsonWriter& json, const Trackball& tb, double time_s, const LayoutReport* layout,
                           const FrameReport* frames) {
  const TrackballSettings& s = tb.settings();
  json.begin_object();
  json.key("time_s").value(time_s);
  write_orientation(json, tb.orientation());
  // The trackball works in the 3D viewport; the window is the layout's when there is one.
  vec2(json, "window_size", layout ? layout->window : tb.viewport());
  json.key("ball").begin_object();
  vec2(json, "center_px", tb.ball().center_px);
  vec2(json, "radius_px", tb.ball().radius_px);
  json.end_object();

  // The same keys and names as an event script's "set" line, so this object can be pasted into one.
  json.key("settings").raw(format_settings_object(s));
  // The camera's orientation in the world [w, x, y, z] (the camera angle's tilt undone): drags turn about
  // camera-space axes taken through it.
  const glm::quat camera = tb.camera_rotation();
  json.key("camera_rotation").begin_array();
  for (float c : {camera.w, camera.x, camera.y, camera.z}) json.value_shortest_float(c);
  json.end_array();

  json.key("dragging").value(tb.dragging());
  json.key("snapping").value(tb.snapping());
  json.key("spinning").value(tb.spinning());
  const double speed = tb.spin_speed_rad_s();
  const glm::dvec3 axis(tb.spin_axis());
  json.key("spin").begin_object();
  json.key("frame").value(name_of(tb.spin_frame()));
  vec3(json, "axis", axis);
  json.key("speed_rad_s").value(speed);
  json.key("speed_deg_s").value(speed * 180.0 / 3.14159265358979323846);
  vec3(json, "angular_velocity_rad_s", axis * speed);
  json.end_object();
  json.key("undo_depth").value(static_cast<unsigned long long>(tb.undo_depth()));
  json.key("redo_depth").value(static_cast<unsigned long long>(tb.redo_depth()));
  if (layout) write_layout(json, *layout);
  if (frames) write_frames(json, *frames);
  json.end_object();
}

std::string trackball_state_json(const Trackball& trackball, double time_s, const LayoutReport* layout,
                                 const FrameReport* frames) {
  JsonWriter json(true);
  write_trackball_state(json, trackball, time_s, layout, frames);
  return json.str();
}

Expected<void> write_trackball_state_file(const std::string& path, const Trackball& trackball, double time_s,
                                          const LayoutReport* layout, const FrameReport* frames) {
  // Atomic: an interrupted or failed write leaves the previous STATE.json as it was.
  return write_file_atomically(path, trackball_state_json(trackball, time_s, layout, frames), "STATE.json");
}

}  // namespace qv
