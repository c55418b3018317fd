#include "ui/panel_settings_ini.h"

#include <cmath>
#include <cstdio>

#include <imgui.h>
#include <imgui_internal.h>
#include <glm/geometric.hpp>

#include "math/euler.h"
#include "math/rotation_spec.h"
#include "ui/recent_files.h"

namespace qv {
namespace {

constexpr const char* kTypeName = "quatview";

std::string quat_text(const glm::dquat& q) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g", q.w, q.x, q.y, q.z);
  return buf;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string triple_text(const glm::dvec3& v) {
  return number_text(v.x) + "," + number_text(v.y) + "," + number_text(v.z);
}

// Three finite numbers "a,b,c", each at most 1e6 in size (typed angles in degrees).
std::optional<glm::dvec3> parse_triple(std::string_view text) {
  glm::dvec3 out(0.0);
  for (int i = 0; i < 3; ++i) {
    std::size_t comma = text.find(',');
    if ((i < 2) != (comma != std::string_view::npos)) return std::nullopt;
    std::optional<double> v = parse_number(text.substr(0, comma));
    if (!v || !std::isfinite(*v) || std::abs(*v) > 1e6) return std::nullopt;
    out[i] = *v;
    text = i < 2 ? text.substr(comma + 1) : std::string_view();
  }
  return out;
}

// Three finite numbers "a,b,c" as floats (the axis demo's point and direction).
std::optional<glm::vec3> parse_float_triple(std::string_view text) {
  glm::vec3 out(0.0f);
  for (int i = 0; i < 3; ++i) {
    std::size_t comma = text.find(',');
    if ((i < 2) != (comma != std::string_view::npos)) return std::nullopt;
    std::optional<double> v = parse_number(text.substr(0, comma));
    if (!v || !std::isfinite(static_cast<float>(*v))) return std::nullopt;
    out[i] = static_cast<float>(*v);
    text = i < 2 ? text.substr(comma + 1) : std::string_view();
  }
  return out;
}

std::optional<int> parse_int(std::string_view text, int lo, int hi) {
  std::optional<double> v = parse_number(text);
  // The range first: a value past long long's (1e45) may not even be converted to test it for a fraction.
  if (!v || !(*v >= lo && *v <= hi) || *v != std::floor(*v)) return std::nullopt;
  return static_cast<int>(*v);
}

}  // namespace

std::string format_panel_settings(const PanelState& s, const AxisDemoSettings& a) {
  std::string out;
  auto line = [&](const char* key, const std::string& value) { out += std::string(key) + "=" + value + "\n"; };
  line("convention", all_euler_conventions()[s.convention_index].name());
  line("method", std::to_string(static_cast<int>(s.interpolation.method)));
  line("from", quat_text(s.interpolation.setup.from));
  line("to", quat_text(s.interpolation.setup.to));
  if (s.interpolation.setup.controls_set) {
    line("control1", quat_text(s.interpolation.setup.control1));
    line("control2", quat_text(s.interpolation.setup.control2));
  }
  line("compare", std::to_string(static_cast<int>(s.interpolation.compare)));
  line("long_way", s.interpolation.setup.long_way ? "1" : "0");
  line("t", number_text(s.interpolation.player.t));
  line("rings", s.gimbal.show_rings ? "1" : "0");
  line("gimbal_preset", std::to_string(static_cast<int>(s.gimbal.preset)));
  line("four_gimbals", s.gimbal.four_gimbals ? "1" : "0");
  line("lecture_frame", s.gimbal.lecture_frame ? "1" : "0");
  line("demo_from_deg", triple_text(s.gimbal.demo.from_deg));
  line("demo_to_deg", triple_text(s.gimbal.demo.to_deg));
  line("demo_speed_per_s", number_text(s.gimbal.demo.speed_per_s));
  line("drift_steps", std::to_string(s.drift.settings.steps));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", s.drift.settings.max_step_deg);
  line("drift_max_step_deg", buf);
  line("drift_correct_every", std::to_string(s.drift.settings.correct_every));
  // Oldest first, so that reading them back with add_recent_file rebuilds the same order.
  for (auto it = s.model.recent.rbegin(); it != s.model.recent.rend(); ++it) line("recent", *it);
  line("narrow_tab", std::to_string(s.panel_layout.narrow_open));
  if (!s.model.output_folder.empty()) line("output_folder", s.model.output_folder);
  line("axis_demo", a.enabled ? "1" : "0");
  line("axis_point", triple_text(glm::dvec3(a.point)));
  line("axis_direction", triple_text(glm::dvec3(a.direction)));
  line("axis_angle_deg", number_text(a.angle_deg));
  line("axis_animate", a.animate ? "1" : "0");
  line("axis_speed_deg_s", number_text(a.speed_deg_s));
  line("axis_draw", a.draw_axis ? "1" : "0");
  line("axis_shader_form", std::to_string(static_cast<int>(a.shader_form)));
  return out;
}

bool read_panel_setting_line(PanelState& s, AxisDemoSettings& a, std::string_view line) {
  std::size_t eq = line.find('=');
  if (eq == std::string_view::npos) return false;
  std::string_view key = line.substr(0, eq), value = line.substr(eq + 1);
  while (!value.empty() && (value.back() == '\r' || value.back() == '\n')) value.remove_suffix(1);
  if (key == "convention") {
    std::optional<EulerConvention> c = parse_euler_convention(value);
    if (!c) return false;
    const auto& all = all_euler_conventions();
    for (int i = 0; i < static_cast<int>(all.size()); ++i)
      if (all[i] == *c) s.convention_index = i;
    return true;
  }
  if (key == "method") {
    auto v = parse_int(value, 0, kInterpolationMethodCount - 1);
    if (!v) return false;
    s.interpolation.method = static_cast<InterpolationMethod>(*v);
    return true;
  }
  if (key == "from" || key == "to") {
    Expected<ParsedRotation> r = parse_rotation_spec("quat:" + std::string(value));
    if (!r) return false;
    (key == "from" ? s.interpolation.setup.from : s.interpolation.setup.to) = r->rotation;
    return true;
  }
  if (key == "control1" || key == "control2") {
    Expected<ParsedRotation> r = parse_rotation_spec("quat:" + std::string(value));
    if (!r) return false;
    (key == "control1" ? s.interpolation.setup.control1 : s.interpolation.setup.control2) = r->rotation;
    s.interpolation.setup.controls_set = true;
    return true;
  }
  if (key == "long_way") {
    auto v = parse_int(value, 0, 1);
    if (!v) return false;
    s.interpolation.setup.long_way = *v == 1;
    return true;
  }
  if (key == "compare") {
    auto v = parse_int(value, 0, 2);
    if (!v) return false;
    s.interpolation.compare = static_cast<CompareMode>(*v);
    return true;
  }
  if (key == "t") {
    std::optional<double> v = parse_number(value);
    if (!v || !(*v >= 0.0 && *v <= 1.0)) return false;
    s.interpolation.player.t = *v;
    return true;
  }
  if (key == "rings") {
    auto v = parse_int(value, 0, 1);
    if (!v) return false;
    s.gimbal.show_rings = *v == 1;
    return true;
  }
  if (key == "gimbal_preset") {
    auto v = parse_int(value, 0, kGimbalPresetCount - 1);
    if (!v) return false;
    s.gimbal.preset = static_cast<GimbalPresetKind>(*v);
    return true;
  }
  if (key == "lecture_frame") {
    auto v = parse_int(value, 0, 1);
    if (!v) return false;
    s.gimbal.lecture_frame = *v == 1;
    return true;
  }
  if (key == "four_gimbals") {
    auto v = parse_int(value, 0, 1);
    if (!v) return false;
    s.gimbal.four_gimbals = *v == 1;
    return true;
  }
  if (key == "demo_from_deg" || key == "demo_to_deg") {
    std::optional<glm::dvec3> v = parse_triple(value);
    if (!v) return false;
    (key == "demo_from_deg" ? s.gimbal.demo.from_deg : s.gimbal.demo.to_deg) = *v;
    return true;
  }
  if (key == "demo_speed_per_s") {
    std::optional<double> v = parse_number(value);
    if (!v || !(*v > 0.0) || *v > 10.0) return false;
    s.gimbal.demo.speed_per_s = *v;
    return true;
  }
  if (key == "drift_steps" || key == "drift_correct_every" || key == "drift_max_step_deg") {
    DriftSettings d = s.drift.settings;
    std::optional<double> v = parse_number(value);
    if (!v) return false;
    if (key == "drift_steps") {
      auto i = parse_int(value, 1, 10000000);
      if (!i) return false;
      d.steps = *i;
    } else if (key == "drift_correct_every") {
      auto i = parse_int(value, 1, 1 << 30);
      if (!i) return false;
      d.correct_every = *i;
    } else {
      d.max_step_deg = static_cast<float>(*v);
    }
    if (!validate(d)) return false;
    s.drift.settings = d;
    return true;
  }
  if (key == "narrow_tab") {
    auto v = parse_int(value, -1, PanelLayoutState::kMaxPanels - 1);
    if (!v) return false;
    s.panel_layout.narrow_open = *v;
    s.saved_narrow_open = *v;
    return true;
  }
  if (key == "axis_demo" || key == "axis_animate" || key == "axis_draw") {
    auto v = parse_int(value, 0, 1);
    if (!v) return false;
    (key == "axis_demo" ? a.enabled : key == "axis_animate" ? a.animate : a.draw_axis) = *v == 1;
    return true;
  }
  if (key == "axis_point" || key == "axis_direction") {
    std::optional<glm::vec3> v = parse_float_triple(value);
    if (!v || (key == "axis_direction" && !(glm::length(*v) > 1e-6f))) return false;
    (key == "axis_point" ? a.point : a.direction) = *v;
    return true;
  }
  if (key == "axis_angle_deg" || key == "axis_speed_deg_s") {
    std::optional<double> v = parse_number(value);
    if (!v || !(std::abs(*v) <= (key == "axis_angle_deg" ? 180.0 : 360.0))) return false;  // the sliders' ranges
    (key == "axis_angle_deg" ? a.angle_deg : a.speed_deg_s) = static_cast<float>(*v);
    return true;
  }
  if (key == "axis_shader_form") {
    auto v = parse_int(value, 0, 1);
    if (!v) return false;
    a.shader_form = static_cast<AxisShaderForm>(*v);
    return true;
  }
  if (key == "output_folder") {
    if (value.empty() || value.front() != '/') return false;
    s.model.output_folder = std::string(value);
    return true;
  }
  if (key == "recent") {
    if (value.empty() || value.front() != '/') return false;  // a relative entry would open another file elsewhere
    add_recent_file(s.model.recent, std::string(value));
    s.model.last_added.clear();
    return true;
  }
  return false;
}

void register_panel_settings_handler(PanelSettingsBinding* binding) {
  ImGuiID hash = ImHashStr(kTypeName);
  if (ImGui::FindSettingsHandler(kTypeName)) return;
  ImGuiSettingsHandler handler;
  handler.TypeName = kTypeName;
  handler.TypeHash = hash;
  handler.UserData = binding;
  handler.ReadOpenFn = [](ImGuiContext*, ImGuiSettingsHandler* h, const char* name) -> void* {
    return std::string_view(name) == "Panels" ? h->UserData : nullptr;
  };
  handler.ReadLineFn = [](ImGuiContext*, ImGuiSettingsHandler*, void* entry, const char* line) {
    if (!entry) return;
    PanelSettingsBinding& kept = *static_cast<PanelSettingsBinding*>(entry);
    read_panel_setting_line(*kept.panels, *kept.axis_demo, line);
  };
  handler.ApplyAllFn = [](ImGuiContext*, ImGuiSettingsHandler* h) {
    PanelSettingsBinding& kept = *static_cast<PanelSettingsBinding*>(h->UserData);
    kept.panels->saved_axis_demo = *kept.axis_demo;  // what was read is what is saved
  };
  handler.WriteAllFn = [](ImGuiContext*, ImGuiSettingsHandler* h, ImGuiTextBuffer* buf) {
    const PanelSettingsBinding& kept = *static_cast<PanelSettingsBinding*>(h->UserData);
    std::string text = format_panel_settings(*kept.panels, *kept.axis_demo);
    buf->appendf("[%s][Panels]\n", kTypeName);
    buf->append(text.c_str());
    buf->append("\n");
  };
  ImGui::GetCurrentContext()->SettingsHandlers.push_back(handler);
}

}  // namespace qv
