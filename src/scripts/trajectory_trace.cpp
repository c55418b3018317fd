// trajectory_trace.cpp: trace lines written, read back strictly, and compared sample by sample.
#include "scripts/trajectory_trace.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fileio/bounded_lines.h"
#include "json/json_parse.h"
#include "json/json_writer.h"
#include "math/quaternion.h"
#include "text/printable.h"

namespace qv {
namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

// The keys of a line, in the order they are written.
constexpr const char* kKeys[] = {"line", "t", "event", "orientation", "mode", "spinning"};

Expected<TraceSample> parse_sample(const JsonValue& v) {
  const auto bad = [](const std::string& why) { return fail(ErrorKind::bad_input, why); };
  if (!v.is_object()) return bad("not a JSON object");
  for (const auto& [key, value] : v.object) {
    (void)value;
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys))
      return bad("unknown key " + quoted_printable(key));
  }
  for (const char* key : kKeys)
    if (!v.find(key)) return bad(std::string("no \"") + key + "\"");
  TraceSample s;
  const JsonValue& line = *v.find("line");
  if (!line.is_number() || !(line.number >= 1 && line.number <= 1e9) || line.number != std::floor(line.number))
    return bad("\"line\" must be a whole number >= 1");
  s.line = static_cast<int>(line.number);
  const JsonValue& t = *v.find("t");
  if (!t.is_number() || !(t.number >= 0.0)) return bad("\"t\" must be a number >= 0");
  s.t_s = t.number;
  const JsonValue& event = *v.find("event");
  if (!event.is_string() || event.string.empty()) return bad("\"event\" must be an event name");
  s.event = event.string;
  const JsonValue& q = *v.find("orientation");
  if (!q.is_array() || q.array.size() != 4 ||
      !std::all_of(q.array.begin(), q.array.end(), [](const JsonValue& c) { return c.is_number(); }))
    return bad("\"orientation\" must be [w, x, y, z]");
  const glm::dquat dq(q.array[0].number, q.array[1].number, q.array[2].number, q.array[3].number);
  if (!is_finite(dq) || std::fabs(glm::length(dq) - 1.0) > 1e-3)
    return bad("\"orientation\" must be a unit quaternion [w, x, y, z]");
  s.orientation = glm::quat(dq);
  const JsonValue& mode = *v.find("mode");
  const std::optional<DragMode> parsed_mode = mode.is_string() ? parse_drag_mode(mode.string) : std::nullopt;
  if (!parsed_mode) return bad("\"mode\" must be \"absolute\" or \"incremental\"");
  s.mode = *parsed_mode;
  const JsonValue& spinning = *v.find("spinning");
  if (!spinning.is_bool()) return bad("\"spinning\" must be true or false");
  s.spinning = spinning.boolean;
  return s;
}

std::string where(const TraceSample& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "line %d (t %.3f s, %s)", s.line, s.t_s, printable(s.event, 16).c_str());
  return buf;
}

}  // namespace

TraceSample trace_sample(const ScriptEvent& event, const Trackball& trackball) {
  TraceSample s;
  s.line = event.line;
  s.t_s = event.t_s;
  s.event = event_name(event);
  s.orientation = trackball.orientation();
  s.mode = trackball.settings().mode;
  s.spinning = trackball.spinning();
  return s;
}

std::string format_trace_sample(const TraceSample& s) {
  JsonWriter json(false);
  json.begin_object();
  json.key("line").value(s.line);
  json.key("t").value_shortest(s.t_s);
  json.key("event").value(s.event);
  json.key("orientation").begin_array();
  for (float c : {s.orientation.w, s.orientation.x, s.orientation.y, s.orientation.z}) json.value_shortest_float(c);
  json.end_array();
  json.key("mode").value(name_of(s.mode));
  json.key("spinning").value(s.spinning);
  json.end_object();
  return json.str();
}

std::string format_trace(const std::vector<TraceSample>& samples) {
  std::string text;
  for (const TraceSample& s : samples) text += format_trace_sample(s) + "\n";
  return text;
}

Expected<std::vector<TraceSample>> read_trace_file(const std::string& path) {
  std::vector<TraceSample> samples;
  LineLimits limits;
  limits.max_line_bytes = 4096;  // a line is about 120 bytes
  limits.max_lines = kMaxTraceSamples;
  const Expected<void> read = read_lines_bounded(path, limits, [&](std::string_view text, std::uint64_t number) {
    if (text.find_first_not_of(" \t\r") == std::string_view::npos) return Expected<void>{};
    const auto at_line = [&](const std::string& why) {
      return fail(ErrorKind::bad_input, "line " + std::to_string(number) + ": " + why);
    };
    const Expected<JsonValue> value = parse_json(text);
    if (!value) return Expected<void>(at_line("not JSON: " + value.error().message));
    Expected<TraceSample> sample = parse_sample(*value);
    if (!sample) return Expected<void>(at_line(sample.error().message));
    samples.push_back(std::move(*sample));
    return Expected<void>{};
  });
  if (!read) return fail_with_prefix("trace " + quoted_printable(path) + ": ", read.error());
  if (samples.empty()) return fail(ErrorKind::bad_input, "trace " + quoted_printable(path) + " has no samples");
  return samples;
}

TraceComparison compare_traces(const std::vector<TraceSample>& actual, const std::vector<TraceSample>& reference,
                               double tolerance_deg) {
  TraceComparison c;
  c.compared = std::min(actual.size(), reference.size());
  std::string first;
  for (std::size_t i = 0; i < c.compared; ++i) {
    const TraceSample& a = actual[i];
    const TraceSample& r = reference[i];
    const double angle_deg = angle_between(glm::dquat(a.orientation), glm::dquat(r.orientation)) * kDegPerRad;
    c.max_angle_deg = std::max(c.max_angle_deg, angle_deg);
    if (c.first_difference >= 0) continue;
    char buf[160];
    if (a.line != r.line || a.t_s != r.t_s || a.event != r.event) {
      first = "sample " + std::to_string(i + 1) + " is " + where(a) + ", the reference's " + where(r) +
              ": traces of different scripts";
    } else if (a.mode != r.mode) {
      first = where(a) + ": mode " + name_of(a.mode) + ", the reference's " + name_of(r.mode);
    } else if (a.spinning != r.spinning) {
      first = where(a) + std::string(": ") + (a.spinning ? "spinning" : "not spinning") + ", the reference " +
              (r.spinning ? "spinning" : "not spinning");
    } else if (!(angle_deg <= tolerance_deg)) {
      std::snprintf(buf, sizeof buf, ": the orientation differs by %.4g deg (tolerance %g deg)", angle_deg,
                    tolerance_deg);
      first = where(a) + buf;
    } else {
      continue;
    }
    c.first_difference = static_cast<int>(i);
  }
  if (c.first_difference < 0 && actual.size() != reference.size()) {
    c.first_difference = static_cast<int>(c.compared);
    first = "the trace has " + std::to_string(actual.size()) + " samples, the reference " +
            std::to_string(reference.size()) + " (the first " + std::to_string(c.compared) + " match)";
  }
  c.pass = c.first_difference < 0;
  char tail[160];
  std::snprintf(tail, sizeof tail, "%zu samples compared, largest orientation difference %.4g deg (tolerance %g deg)",
                c.compared, c.max_angle_deg, tolerance_deg);
  c.summary = c.pass ? std::string("PASS: ") + tail : "FAIL: first difference: " + first + "; " + tail;
  return c;
}

}  // namespace qv
