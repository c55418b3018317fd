#include "ui/interpolation_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "math/axis_angle.h"
#include "math/quaternion.h"
#include "math/rotation_spec.h"
#include "ui/message_line.h"
#include "ui/number_format.h"
#include "ui/orientation_panel.h"
#include "ui/plot.h"
#include "ui/value_slider.h"

namespace qv {
namespace {

const char* const kShortNames[kInterpolationMethodCount] = {"Euler", "matrix", "nlerp", "slerp", "spline", "Bezier"};

std::string describe(const glm::dquat& q) {
  AxisAngle aa = quat_to_axis_angle(q);
  if (!aa.axis_defined) return "0 deg, axis undefined";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s deg about (%s, %s, %s)",
                format_number(aa.angle_rad * 57.29577951308232, NumberKind::degrees_short).c_str(),
                format_number(aa.axis.x, NumberKind::fraction).c_str(),
                format_number(aa.axis.y, NumberKind::fraction).c_str(),
                format_number(aa.axis.z, NumberKind::fraction).c_str());
  return buf;
}

glm::vec4 to_vec4(ImU32 c) {
  ImVec4 v = ImGui::ColorConvertU32ToFloat4(c);
  return {v.x, v.y, v.z, v.w};
}

// The Bezier's two middle controls: each shown, set from the current orientation or typed as a SPEC.
void draw_bezier_controls(const glm::dquat& current, PanelState& state, PanelOutput& out) {
  InterpolationPanelState& s = state.interpolation;
  auto [c1, c2] = bezier_controls(s.setup);
  glm::dquat controls[2] = {c1, c2};
  ImGui::TextDisabled("De Casteljau by slerp on 1, B, C, 2");
  for (int i = 0; i < 2; ++i) {
    ImGui::PushID(i);
    ImGui::Text("%c: %s", i == 0 ? 'B' : 'C', describe(controls[i]).c_str());
    if (ImGui::SmallButton("set from current")) {
      controls[i] = current;
      s.setup.controls_set = true;
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("go to")) out.orientation = glm::quat(controls[i]), out.orientation_step = true;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::InputTextWithHint("##spec", "SPEC, Enter", s.control_text[i].data(), s.control_text[i].size(),
                                 ImGuiInputTextFlags_EnterReturnsTrue)) {
      Expected<ParsedRotation> parsed = parse_rotation_spec(s.control_text[i].data());
      if (parsed) {
        controls[i] = parsed->rotation;
        s.setup.controls_set = true;
        s.control_error.clear();
      } else {
        s.control_error = parsed.error().message;
      }
    }
    ImGui::PopID();
  }
  refusal_line(s.control_error);
  if (s.setup.controls_set) {
    s.setup.control1 = controls[0];
    s.setup.control2 = controls[1];
    if (ImGui::SmallButton("controls back onto the slerp arc")) s.setup.controls_set = false;
  }
}

// Which arc slerp takes on S3: the short one, or with "the long way" the rest of the great circle.
void draw_slerp_arc(PanelState& state) {
  InterpolationPanelState& s = state.interpolation;
  if (ImGui::Checkbox("the long way", &s.setup.long_way)) state.settings_dirty = true;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "slerp on the other arc of the great circle through 1 and 2 on the unit sphere S3:\n"
        "the same end rotation, reached by turning 360 deg minus the short turn");
  const Expected<SlerpPlan> plan = slerp_plan(s.setup);
  ImGui::PushTextWrapPos(0.0f);
  if (!plan) {
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "no long way: %s", plan.error().message.c_str());
  } else {
    const double turn_deg = 2.0 * plan->theta_rad * 57.29577951308232;
    ImGui::TextDisabled("%s arc: q1.q2 = %s, theta = %s deg on S3, turns %s deg", plan->long_way ? "long" : "short",
                        format_number(glm::dot(plan->from, plan->to), NumberKind::unit).c_str(),
                        format_number(plan->theta_rad * 57.29577951308232, NumberKind::degrees_short).c_str(),
                        format_number(turn_deg, NumberKind::degrees_short).c_str());
  }
  ImGui::PopTextWrapPos();
}

}  // namespace

const std::array<ImU32, kInterpolationMethodCount>& interpolation_method_colors() {
  static const std::array<ImU32, kInterpolationMethodCount> colors = {
      IM_COL32(240, 100, 90, 255), IM_COL32(240, 190, 60, 255),  IM_COL32(110, 200, 110, 255),
      IM_COL32(90, 160, 255, 255), IM_COL32(200, 120, 240, 255), IM_COL32(240, 140, 200, 255)};
  return colors;
}

ComparisonGrid comparison_grid(int rows, int columns, float radius, float viewport_aspect) {
  const float aspect = std::isfinite(viewport_aspect) && viewport_aspect > 0.0f ? viewport_aspect : 1.0f;
  const float r = radius > 0.0f ? radius : 1.0f;
  const float half_w = kVisibleHalf * r * std::max(aspect, 1.0f), half_h = kVisibleHalf * r / std::min(aspect, 1.0f);
  const int n_rows = std::max(rows, 1), n_columns = std::max(columns, 1);
  // Bands for the labels: a fifth of the width at the left (row names), a tenth of the height on top (t).
  const float left = 0.2f * 2.0f * half_w, top = 0.1f * 2.0f * half_h;
  ComparisonGrid g;
  g.cell_w = (2.0f * half_w - left) / static_cast<float>(n_columns);
  g.cell_h = (2.0f * half_h - top) / static_cast<float>(n_rows);
  g.origin = {-half_w + left + 0.5f * g.cell_w, half_h - top - 0.5f * g.cell_h, 0.0f};
  g.scale = 0.42f * std::min(g.cell_w, g.cell_h) / r;
  return g;
}

void update_interpolation(const PanelContext& context, PanelState& state, PanelOutput& out) {
  InterpolationPanelState& s = state.interpolation;
  s.setup.convention = all_euler_conventions()[state.convention_index];
  if (context.trackball_status.dragging && s.player.playing) pause(s.player);  // the user takes over
  if (s.player.playing) {
    advance(s.player, context.dt_s);
    out.animating = true;
    if (s.compare == CompareMode::off) {
      if (auto q = interpolate(s.method, s.setup, s.player.t)) out.orientation = glm::quat(*q);
    }
  }
  if (s.compare == CompareMode::off) return;
  out.hide_model = true;
  const float r = context.model.radius > 0.0f ? context.model.radius : 1.0f;
  const bool strips = s.compare == CompareMode::strips;
  const int samples = strips ? std::clamp(s.strip_samples, 2, 9) : 1;
  // Strips: a row per method, a column per t. Side by side: one row, a column per method, all at t.
  // Side by side: the methods in as many rows as make the copies largest in this viewport.
  int side_rows = 1;
  float best = 0.0f;
  for (int rows : {1, 2, 3, 6}) {
    ComparisonGrid g = comparison_grid(rows, kInterpolationMethodCount / rows, r, context.viewport_aspect);
    if (g.scale > best) best = g.scale, side_rows = rows;
  }
  const int side_columns = kInterpolationMethodCount / side_rows;
  const ComparisonGrid grid = strips ? comparison_grid(kInterpolationMethodCount, samples, r, context.viewport_aspect)
                                     : comparison_grid(side_rows, side_columns, r, context.viewport_aspect);
  const glm::vec3 c = context.pivot;
  const glm::vec4 grey(0.8f, 0.82f, 0.86f, 1.0f);
  for (int m = 0; m < kInterpolationMethodCount; ++m) {
    for (int k = 0; k < samples; ++k) {
      double t = strips ? static_cast<double>(k) / (samples - 1) : s.player.t;
      std::optional<glm::dquat> q = interpolate(static_cast<InterpolationMethod>(m), s.setup, t);
      if (!q) continue;  // matrix lerp through a singular matrix: no orientation to show
      GhostCopy ghost;
      ghost.orientation = glm::quat(*q);
      ghost.scale = grid.scale;
      ghost.offset = strips ? grid.cell(m, k) : grid.cell(m / side_columns, m % side_columns);
      out.ghosts.push_back(ghost);
    }
    // Each row (strips) or column (side by side) is named by its method, in the method's colour.
    SceneLabel name;
    name.text = name_of(static_cast<InterpolationMethod>(m));
    name.color = to_vec4(interpolation_method_colors()[m]);
    if (strips) {
      name.at = c + grid.row_label(m);
      name.anchor = {1.0f, 0.5f};  // right-aligned against its row
    } else {
      name.text = kShortNames[m];
      name.at = c + grid.cell(m / side_columns, m % side_columns) - glm::vec3(0.0f, 0.45f * grid.cell_h, 0.0f);
      name.anchor = {0.5f, 1.0f};
    }
    out.labels.push_back(name);
  }
  // Columns by their t (strips), or the one t they all show (side by side).
  if (strips) {
    for (int k = 0; k < samples; ++k) {
      SceneLabel label;
      label.text = "t = " + format_number(static_cast<double>(k) / (samples - 1), NumberKind::fraction).str();
      label.at = c + grid.column_label(k);
      label.color = grey;
      out.labels.push_back(label);
    }
  } else {
    SceneLabel label;
    label.text = "all at t = " + format_number(s.player.t, NumberKind::parameter).str();
    label.at = c + grid.cell(0, 0) + glm::vec3(-0.5f * grid.cell_w, 0.5f * grid.cell_h, 0.0f);
    label.anchor = {0.0f, 1.0f};
    label.color = grey;
    out.labels.push_back(label);
  }
}

void draw_interpolation_panel(const PanelContext& context, PanelState& state, PanelOutput& out) {
  InterpolationPanelState& s = state.interpolation;
  glm::dquat current(context.orientation);

  ImGui::Text("1: %s", describe(s.setup.from).c_str());
  if (ImGui::Button("Set 1 from current")) s.setup.from = current, state.settings_dirty = true;
  ImGui::SameLine();
  if (ImGui::Button("Go to 1"))
    scrub(s.player, 0.0), out.orientation = glm::quat(s.setup.from), out.orientation_step = true;
  ImGui::Text("2: %s", describe(s.setup.to).c_str());
  if (ImGui::Button("Set 2 from current")) s.setup.to = current, state.settings_dirty = true;
  ImGui::SameLine();
  if (ImGui::Button("Go to 2"))
    scrub(s.player, 1.0), out.orientation = glm::quat(s.setup.to), out.orientation_step = true;
  ImGui::Text(
      "apart: %s deg",
      format_number(angle_between(s.setup.from, s.setup.to) * 57.29577951308232, NumberKind::degrees_short).c_str());

  int method = static_cast<int>(s.method);
  const char* names[kInterpolationMethodCount];
  for (int i = 0; i < kInterpolationMethodCount; ++i) names[i] = name_of(static_cast<InterpolationMethod>(i));
  if (ImGui::Combo("method", &method, names, kInterpolationMethodCount)) {
    s.method = static_cast<InterpolationMethod>(method);
    state.settings_dirty = true;
  }
  if (s.method == InterpolationMethod::euler_lerp && draw_convention_combo(state.convention_index))
    state.settings_dirty = true;
  if (s.method == InterpolationMethod::bezier) draw_bezier_controls(current, state, out);
  if (s.method == InterpolationMethod::slerp) draw_slerp_arc(state);
  if (s.method == InterpolationMethod::spline) {
    ImGui::Text("middle keys: %d", static_cast<int>(s.setup.middle_keys.size()));
    ImGui::SameLine();
    if (ImGui::SmallButton("add current")) s.setup.middle_keys.push_back(current);
    ImGui::SameLine();
    if (ImGui::SmallButton("clear")) s.setup.middle_keys.clear();
  }

  float duration = static_cast<float>(s.player.duration_s);
  if (value_slider("duration", &duration, 0.2f, 10.0f, NumberKind::fraction, "s, 1 to 2") && duration > 0.0f)
    s.player.duration_s = duration;
  int mode = static_cast<int>(s.player.mode);
  const char* modes[] = {"loop", "ping-pong", "once"};
  if (ImGui::Combo("play mode", &mode, modes, 3)) s.player.mode = static_cast<PlayMode>(mode);
  if (ImGui::Button(s.player.playing ? "Pause" : "Play", ImVec2(60.0f, 0.0f))) {
    if (s.player.playing)
      pause(s.player);
    else
      play(s.player);
  }
  ImGui::SameLine();
  float t = static_cast<float>(s.player.t);
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("t").x - ImGui::GetStyle().ItemInnerSpacing.x * 2.0f);
  if (value_slider("t", &t, 0.0f, 1.0f, NumberKind::parameter, "")) {
    scrub(s.player, t);
    if (s.compare == CompareMode::off)
      if (auto q = interpolate(s.method, s.setup, s.player.t)) out.orientation = glm::quat(*q);
  }

  int compare = static_cast<int>(s.compare);
  const char* compares[] = {"off", "side by side at t", "strips over t"};
  if (ImGui::Combo("compare", &compare, compares, 3)) {
    s.compare = static_cast<CompareMode>(compare);
    state.settings_dirty = true;
  }
  if (s.compare == CompareMode::strips) value_slider_int("per strip", &s.strip_samples, 2, 9, "");
  if (s.compare != CompareMode::off)
    ImGui::TextDisabled(s.compare == CompareMode::strips ? "rows top to bottom, t = 0 left to 1 right"
                                                         : "left to right, in the legend's order");

  // Angular speed over t: slerp is flat; nlerp and matrix lerp sag at the ends and peak in the middle.
  std::vector<PlotSeries> series;
  for (int m = 0; m < kInterpolationMethodCount; ++m)
    series.push_back({kShortNames[m], angular_speed_curve(static_cast<InterpolationMethod>(m), s.setup, 65),
                      interpolation_method_colors()[m]});
  PlotOptions options;
  options.size = ImVec2(0.0f, 110.0f);
  options.marker_x = s.player.t;
  options.x_label = "t from 0 to 1";
  options.y_label = "angular speed, degrees per unit t";
  ImGui::TextDisabled("angular speed over t (degrees per unit t)");
  draw_plot("speed", series, options);
}

}  // namespace qv
