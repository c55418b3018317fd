#include "report/lab_report.h"

#include <cstdio>
#include <optional>
#include <string>

#include "lab/lab_format.h"

namespace qv {
namespace {

void optional_number(JsonWriter& json, const char* key, const std::optional<double>& v) {
  json.key(key);
  if (v)
    json.value(*v);
  else
    json.null();
}

}  // namespace

void write_lab_json(JsonWriter& json, const LabResult& r) {
  json.begin_object();
  json.key("path").begin_object();
  json.key("name").value(r.path.name);
  const double window[2] = {r.path.window.x, r.path.window.y};
  json.key("window").numbers(window, 2);
  json.key("events").value(static_cast<unsigned long long>(r.path.points.size()));
  json.key("closed").value(r.path.closed());
  json.end_object();
  json.key("radius_fraction").value_shortest_float(r.radius_fraction);
  json.key("variants").begin_array();
  for (const LabMeasures& m : r.variants) {
    const TrackballSettings& s = m.variant.settings;
    json.begin_object();
    json.key("name").value(m.variant.name);
    json.key("surface").value(s.mode == DragMode::turntable ? "none" : name_of(s.surface));
    json.key("angle").value(s.mode == DragMode::turntable ? "none" : name_of(effective_arc_angle(s)));
    json.key("mode").value(name_of(s.mode));
    optional_number(json, "closed_loop_deg", m.closed_loop_deg);
    json.key("rim_jump_deg").value(m.rim_jump_deg);
    json.key("homogeneity").value(m.homogeneity);
    json.key("min_deg_per_px").value(m.min_deg_per_px);
    json.key("max_deg_per_px").value(m.max_deg_per_px);
    optional_number(json, "roll_deg", m.roll_deg);
    json.key("follow_deg").value(m.follow_deg);
    const double q[4] = {m.end.w, m.end.x, m.end.y, m.end.z};
    json.key("end_quat_wxyz").numbers(q, 4);
    json.end_object();
  }
  json.end_array();
  json.end_object();
}

void write_lab_table(std::ostream& out, const LabResult& r) {
  char line[160];
  std::snprintf(line, sizeof line, "path %s: %zu events in a %gx%g window, ball radius %g%s\n", r.path.name.c_str(),
                r.path.points.size(), double(r.path.window.x), double(r.path.window.y), double(r.radius_fraction),
                r.path.closed() ? ", closed" : ", open (no closed loop or roll)");
  out << line;
  std::snprintf(line, sizeof line, "%-28s %15s %12s %11s %9s %10s\n", "variant", "closed_loop_deg", "rim_jump_deg",
                "homogeneity", "roll_deg", "follow_deg");
  out << line;
  for (const LabMeasures& m : r.variants) {
    std::snprintf(line, sizeof line, "%-28s %15s %12s %11s %9s %10s\n", m.variant.name.c_str(),
                  format_lab_value(m.closed_loop_deg, 2).c_str(), format_lab_value(m.rim_jump_deg, 2).c_str(),
                  format_lab_value(m.homogeneity, 3).c_str(), format_lab_value(m.roll_deg, 2).c_str(),
                  format_lab_value(m.follow_deg, 2).c_str());
    out << line;
  }
}

}  // namespace qv
