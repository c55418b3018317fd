#include "ui/gimbal_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "ui/value_slider.h"

#include "lessons/four_gimbals.h"
#include "lessons/gimbal_rings.h"
#include "math/quaternion.h"
#include "ui/message_line.h"
#include "ui/number_format.h"
#include "ui/orientation_panel.h"

namespace qv {
namespace {

constexpr double kDegToRad = 0.017453292519943295;
const glm::vec4 kRedundantRingColor{0.85f, 0.85f, 0.85f, 1.0f};  // the fourth gimbal: not an axis colour

// Apollo's gimbal angles read 0 to 360, as the spacecraft's displays showed them.
bool reads_0_to_360(const GimbalPreset& preset) { return preset.kind == GimbalPresetKind::apollo11; }

glm::dvec3 displayed(const GimbalPreset& preset, glm::dvec3 deg) {
  if (reads_0_to_360(preset))
    for (int i = 0; i < 3; ++i)
      if (deg[i] < 0.0) deg[i] += 360.0;
  return deg;
}

// Keeps the sliders' triple while it still builds the live orientation; re-reads it from the orientation
// when something else (a drag, a typed value) moved the model. At gimbal lock many triples give the same
// orientation, and re-reading every frame would snap the user's split of the turn back to the canonical one.
// `current` is the orientation as this frame leaves it (a request already made this frame counts).
void sync_angles(const glm::quat& current, PanelState& state, const GimbalPreset& preset) {
  GimbalPanelState& g = state.gimbal;
  glm::dquat built = euler_degrees_to_quat(g.angles_deg, preset.convention);
  if (g.synced && angle_between(built, glm::dquat(current)) < 1e-5) return;
  g.angles_deg = displayed(preset, quat_to_euler(glm::dquat(current), preset.convention).angles_rad / kDegToRad);
  g.synced = true;
}

// The sliders' triple, set and sent as the orientation (one undo step for a button, live for a slider).
void set_angles(PanelState& state, const GimbalPreset& preset, const glm::dvec3& deg, bool step, PanelOutput& out) {
  state.gimbal.angles_deg = deg;
  state.gimbal.synced = true;
  out.orientation = glm::quat(euler_degrees_to_quat(deg, preset.convention));
  out.orientation_step = step;
}

std::string ring_line(const GimbalPreset& preset) {
  // Rings nest in the order of the equivalent intrinsic sequence: extrinsic conventions run backwards.
  std::string text = "rings: ";
  for (int k = 0; k < 3; ++k) {
    int letter = preset.convention.intrinsic ? k : 2 - k;
    if (k > 0) text += ", ";
    text += std::string(preset.ring_names[letter]) + " = " + slider_label(preset, letter);
  }
  return text;
}

// A ring as a solid torus, and its label: the axis letter it turns about and its angle, at the point of
// the ring nearest `toward` (a different world direction per ring, so the labels do not overlap).
void add_ring(const GimbalRing& ring, const glm::vec3& center, float radius, const glm::vec4& color,
              const std::string& name, double angle_deg, const glm::vec3& toward, PanelOutput& out) {
  SceneRing solid;
  solid.center = center;
  solid.u = glm::vec3(ring.u);
  solid.v = glm::vec3(ring.v);
  solid.radius = radius;
  solid.color = color;
  out.rings.push_back(solid);
  glm::vec3 axis(ring.axis);
  glm::vec3 d = toward - glm::dot(toward, axis) * axis;
  d = glm::length(d) > 1e-3f ? glm::normalize(d) : solid.u;
  SceneLabel label;
  label.at = center + radius * 1.06f * d;
  label.text = name + " " + format_number(angle_deg, NumberKind::degrees_short).str() + "\xC2\xB0";
  label.color = glm::mix(color, glm::vec4(1.0f), 0.35f);
  label.anchor = {d.x >= 0.0f ? 0.0f : 1.0f, 0.5f};
  out.labels.push_back(label);
}

const glm::vec3 kLabelToward[4] = {{-1.0f, 1.0f, 0.4f}, {1.0f, 1.0f, 0.4f}, {1.0f, -1.0f, 0.4f}, {-1.0f, -1.0f, 0.4f}};

void draw_three_rings(const PanelContext& context, const GimbalPanelState& g, const GimbalPreset& preset,
                      const glm::vec3& center, float scale, PanelOutput& out) {
  GimbalRings rings = gimbal_rings(g.angles_deg * kDegToRad, preset.convention);
  float r = (context.model.radius > 0.0f ? context.model.radius : 1.0f) * scale;
  const float radii[3] = {1.0f * r, 0.88f * r, 0.76f * r};
  bool locked = rings.alignment >= std::cos(kGimbalWarningDeg * kDegToRad);
  for (int i = 0; i < 3; ++i) {
    const GimbalRing& ring = rings.rings[static_cast<std::size_t>(i)];
    glm::vec4 color = locked && i != 1 ? kRingWarningColor : ring_axis_color(ring.axis_index);
    std::string name(1, static_cast<char>((preset.convention.intrinsic ? 'X' : 'x') + ring.axis_index));
    add_ring(ring, center, radii[i], color, name, ring.angle_rad / kDegToRad, kLabelToward[i], out);
  }
}

void draw_four_rings(const PanelContext& context, const FourGimbalAngles& angles, const GimbalPreset& preset,
                     const glm::vec3& center, float scale, PanelOutput& out) {
  FourGimbalRings rings = four_gimbal_rings(angles, preset.convention);
  float r = (context.model.radius > 0.0f ? context.model.radius : 1.0f) * scale;
  const float radii[4] = {1.12f * r, 1.0f * r, 0.88f * r, 0.76f * r};
  bool locked = rings.alignment >= std::cos(kGimbalWarningDeg * kDegToRad);
  for (int i = 0; i < 4; ++i) {
    const GimbalRing& ring = rings.rings[static_cast<std::size_t>(i)];
    glm::vec4 color =
        i == 0 ? kRedundantRingColor : (locked && i != 2 ? kRingWarningColor : ring_axis_color(ring.axis_index));
    std::string name(1, static_cast<char>((preset.convention.intrinsic ? 'X' : 'x') + ring.axis_index));
    if (i == 0) name = "4th " + name;
    add_ring(ring, center, radii[i], color, name, ring.angle_rad / kDegToRad, kLabelToward[i], out);
  }
}

// Said once, where the sliders are: which axes the model is shown on, and the choice of the lecture's.
void draw_frame_note(PanelState& state, const GimbalPreset& preset) {
  GimbalPanelState& g = state.gimbal;
  if (preset.kind == GimbalPresetKind::apollo11) {
    ImGui::TextDisabled("on the model's own axes");
    return;
  }
  if (ImGui::Checkbox("lecture's frame: nose y, up z", &g.lecture_frame)) {
    g.synced = false;
    state.settings_dirty = true;
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "while this panel is open the model is shown turned from its own axes (glTF: nose +z, up +y)\n"
        "into the lecture's, so roll turns about the nose as on the slide; the orientation is the same");
  if (!g.lecture_frame)
    ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.1f, 1.0f),
                       "the model's axes differ from the lecture's: nose +z, up +y, so roll (about y) turns about "
                       "its up");
}

}  // namespace

glm::quat gimbal_view_tilt() {
  // The three-quarter view, whatever the camera angle: at the zero pose the rings' planes (the coordinate
  // planes) are all seen at an angle, none edge-on.
  return camera_angle_tilt(CameraAngle::three_quarter);
}

glm::quat panel_view_tilt(const PanelOutput& out, CameraAngle angle) {
  if (!out.gimbal_view && !out.lecture_view) return camera_angle_tilt(angle);
  const glm::quat tilt = gimbal_view_tilt();
  if (!out.lecture_view) return tilt;
  return glm::normalize(tilt * glm::angleAxis(glm::radians(-90.0f), glm::vec3(1.0f, 0.0f, 0.0f)));  // +z up
}

GimbalPreset current_gimbal_preset(const PanelState& state) {
  return gimbal_preset(state.gimbal.preset, all_euler_conventions()[state.convention_index],
                       state.gimbal.lecture_frame);
}

glm::vec3 gimbal_pair_offset(bool four, float radius, float viewport_aspect) {
  if (viewport_aspect > 1.0f) return {(four ? 0.55f : -0.55f) * radius, 0.0f, 0.0f};
  return {0.0f, (four ? -0.5f : 0.5f) * radius, 0.0f};
}

void update_gimbal_panel(const PanelContext& context, PanelState& state, PanelOutput& out) {
  GimbalPanelState& g = state.gimbal;
  const GimbalPreset preset = current_gimbal_preset(state);
  if (context.trackball_status.dragging && g.demo.player.playing) pause(g.demo.player);  // the user takes over
  if (g.demo.player.playing) {
    advance_euler_demo(g.demo, context.dt_s);
    set_angles(state, preset, letters_from_named(preset, euler_demo_angles_deg(g.demo, g.demo.player.t)), false, out);
    out.animating = true;
  }
  if (!context.gimbal_panel_open || context.model.path.empty()) return;
  // While the panel is open the model is shown on the preset's axes (the lecture's frame: nose y, up z).
  if (preset.frame == AxesFrame::lecture) {
    out.model_frame = lecture_from_model();
    out.lecture_view = true;
  }
  // The rings belong to the open panel, and are the current model's (its size and rotation centre).
  if (!g.show_rings && !g.four_gimbals) return;
  out.gimbal_view = true;
  glm::quat q = out.orientation ? *out.orientation : context.orientation;
  sync_angles(q, state, preset);
  if (!g.four_gimbals) {
    draw_three_rings(context, g, preset, context.pivot, 1.0f, out);
    return;
  }
  // On the same orientation, one above the other (the middle of the window is taller than it is wide
  // between the panel columns): three gimbals above, four below.
  float radius = context.model.radius > 0.0f ? context.model.radius : 1.0f;
  out.hide_model = true;
  for (bool four : {false, true}) {
    GhostCopy ghost;
    ghost.orientation = q;
    ghost.scale = kGimbalPairScale;
    ghost.offset = gimbal_pair_offset(four, radius, context.viewport_aspect);
    out.ghosts.push_back(ghost);
  }
  draw_three_rings(context, g, preset, context.pivot + gimbal_pair_offset(false, radius, context.viewport_aspect),
                   kGimbalPairScale, out);
  FourGimbalAngles four = four_gimbal_angles(glm::dquat(q), preset.convention, g.redundant_rad);
  g.redundant_rad = four.redundant_rad;
  draw_four_rings(context, four, preset, context.pivot + gimbal_pair_offset(true, radius, context.viewport_aspect),
                  kGimbalPairScale, out);
}

void draw_gimbal_panel(const PanelContext& context, PanelState& state, PanelOutput& out) {
  GimbalPanelState& g = state.gimbal;
  int preset_index = static_cast<int>(g.preset);
  const EulerConvention& shared = all_euler_conventions()[state.convention_index];
  if (ImGui::BeginCombo("preset", gimbal_preset(g.preset, shared).title)) {
    for (int i = 0; i < kGimbalPresetCount; ++i) {
      GimbalPreset p = gimbal_preset(static_cast<GimbalPresetKind>(i), shared);
      if (ImGui::Selectable(p.title, i == preset_index)) {
        g.preset = static_cast<GimbalPresetKind>(i);
        g.synced = false;
        state.settings_dirty = true;
      }
    }
    ImGui::EndCombo();
  }
  if (g.preset == GimbalPresetKind::convention && draw_convention_combo(state.convention_index)) {
    state.settings_dirty = true;
    g.synced = false;
  }
  const GimbalPreset preset = current_gimbal_preset(state);
  sync_angles(out.orientation ? *out.orientation : context.orientation, state, preset);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("%s", preset.formula);
  draw_frame_note(state, preset);
  ImGui::PopTextWrapPos();

  // --- Euler angles ---
  bool changed = false;
  const bool tait_bryan = !preset.convention.is_proper();
  glm::dvec3 angles = g.angles_deg;
  for (int i : preset.named_order) {  // in the lecture's order: yaw, pitch, roll
    float v = static_cast<float>(angles[i]);
    float lo = -180.0f, hi = 180.0f;
    if (reads_0_to_360(preset))
      lo = 0.0f, hi = 360.0f;
    else if (i == 1)
      lo = tait_bryan ? -90.0f : 0.0f, hi = tait_bryan ? 90.0f : 180.0f;
    std::string label = slider_label(preset, i);
    if (value_slider(label.c_str(), &v, lo, hi, NumberKind::degrees_short, "deg", nullptr, ImGuiSliderFlags_AlwaysClamp,
                     "-888.8 deg") &&
        std::isfinite(v)) {
      angles[i] = v;
      changed = true;
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("the %s ring; turns right-handed about +%c of the %s", preset.ring_names[i],
                        static_cast<char>('x' + preset.convention.axes[i]),
                        preset.convention.intrinsic ? "turned axes" : "fixed axes");
  }
  if (changed) set_angles(state, preset, angles, false, out);
  if (ImGui::Button("Lock it")) {  // the middle angle at its singular value: the classic demonstration
    glm::dvec3 a = g.angles_deg;
    a[1] = tait_bryan ? 90.0 : 0.0;
    set_angles(state, preset, a, true, out);
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("set the middle angle to its singular value");
  ImGui::SameLine();
  if (ImGui::Button("Zero")) set_angles(state, preset, glm::dvec3(0.0), true, out);
  if (preset.kind == GimbalPresetKind::aircraft) {
    ImGui::SameLine();
    if (ImGui::Button("the slide's values"))
      set_angles(state, preset,
                 letters_from_named(preset, {kLectureSliderYawDeg, kLectureSliderPitchDeg, kLectureSliderRollDeg}),
                 true, out);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("yaw 136, pitch 19.8, roll 12.8: the sliders on the lecture's slide (rpy:12.8,19.8,136)");
  }
  if (preset.pad_deg) {
    ImGui::SameLine();
    if (ImGui::Button("Collins' pad values")) set_angles(state, preset, *preset.pad_deg, true, out);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Apollo 11, 104:59:43, Collins: \"... the Pad values of roll 270, pitch 101, yaw 45.\"");
  }
  // The margin to lock, always: how far the middle gimbal is from its singular value.
  double margin_deg = gimbal_margin_rad(g.angles_deg[1] * kDegToRad, preset.convention) / kDegToRad;
  ImVec4 margin_color = margin_deg < kGimbalWarningDeg ? kWarningColor : ImVec4(0.7f, 0.8f, 0.7f, 1.0f);
  message_line("margin to gimbal lock: " + format_number(margin_deg, NumberKind::fraction).str() + " deg (" +
                   preset.ring_names[1] + " " + preset.angle_names[1] + " at " +
                   format_number(g.angles_deg[1], NumberKind::degrees_short).str() + " deg)",
               margin_color);
  message_line(margin_deg < kGimbalWarningDeg
                   ? "gimbal lock: the outer and inner rings turn the model about nearly the same axis"
                   : "",
               kWarningColor);

  // --- Animation: the typed triples, lerped as typed ---
  if (ImGui::CollapsingHeader("Animation", ImGuiTreeNodeFlags_DefaultOpen)) {
    EulerDemo& demo = g.demo;
    if (ImGui::BeginTable("orientations", 4, ImGuiTableFlags_SizingStretchSame)) {
      ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed);
      for (const char* title : preset.column_titles) ImGui::TableSetupColumn(title);
      ImGui::TableHeadersRow();
      for (int row = 0; row < 2; ++row) {
        glm::dvec3& triple = row == 0 ? demo.from_deg : demo.to_deg;
        ImGui::PushID(row);
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::Text("Orientation %d", row + 1);
        for (int i = 0; i < 3; ++i) {
          ImGui::TableSetColumnIndex(i + 1);
          ImGui::PushID(i);
          ImGui::SetNextItemWidth(-1.0f);
          double v = triple[i];
          if (ImGui::InputDouble("##a", &v, 0.0, 0.0, "%.1f") && std::isfinite(v) && std::abs(v) <= 1e6) {
            triple[i] = v;
            state.settings_dirty = true;
          }
          ImGui::PopID();
        }
        ImGui::PopID();
      }
      ImGui::EndTable();
    }
    for (int row = 0; row < 2; ++row) {
      if (row > 0) ImGui::SameLine();
      if (ImGui::Button(row == 0 ? "1: set from current" : "2: set from current")) {
        (row == 0 ? demo.from_deg : demo.to_deg) = named_from_letters(preset, g.angles_deg);
        state.settings_dirty = true;
      }
    }
    float speed = static_cast<float>(demo.speed_per_s);
    if (value_slider("speed/sec", &speed, 0.05f, 2.0f, NumberKind::fraction, "of the way") && std::isfinite(speed) &&
        speed > 0.0f)
      demo.speed_per_s = speed;
    if (ImGui::Button(demo.player.playing ? "Pause" : "Animate", ImVec2(70.0f, 0.0f))) {
      if (demo.player.playing)
        pause(demo.player);
      else
        play(demo.player);
    }
    ImGui::SameLine();
    float t = static_cast<float>(demo.player.t);
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("t").x - ImGui::GetStyle().ItemInnerSpacing.x * 2.0f);
    if (value_slider("t", &t, 0.0f, 1.0f, NumberKind::parameter, "")) {
      scrub(demo.player, t);
      set_angles(state, preset, letters_from_named(preset, euler_demo_angles_deg(demo, demo.player.t)), false, out);
    }
    ImGui::TextDisabled("lerps the typed angles; the sliders follow");
  }

  // --- Gimbals ---
  if (ImGui::CollapsingHeader("Gimbals", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (ImGui::Checkbox("display gimbals", &g.show_rings)) state.settings_dirty = true;
    ImGui::SameLine();
    if (ImGui::Checkbox("3 and 4 gimbals", &g.four_gimbals)) state.settings_dirty = true;
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "above: the three gimbals; below: a fourth, outermost gimbal (white) turned so that\n"
          "the middle one stays at right angles: it never locks on the same path");
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", ring_line(preset).c_str());
    if (g.four_gimbals) {
      FourGimbalAngles four = four_gimbal_angles(glm::dquat(context.orientation), preset.convention, g.redundant_rad);
      double four_margin = gimbal_margin_rad(four.angles_rad[1], preset.convention) / kDegToRad;
      const bool wide = context.viewport_aspect > 1.0f;
      ImGui::Text("%s, 3 gimbals: %s deg from lock", wide ? "left" : "above",
                  format_number(margin_deg, NumberKind::degrees_short).c_str());
      ImGui::Text("%s, 4 gimbals: %s deg from lock (4th gimbal at %s deg about %c)", wide ? "right" : "below",
                  format_number(four_margin, NumberKind::degrees_short).c_str(),
                  format_number(four.redundant_rad / kDegToRad, NumberKind::degrees_short).c_str(),
                  static_cast<char>('x' + redundant_axis(preset.convention)));
    }
    ImGui::PopTextWrapPos();
  }
}

}  // namespace qv
