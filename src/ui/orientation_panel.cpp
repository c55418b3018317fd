#include "ui/orientation_panel.h"

#include <cfloat>
#include <cmath>
#include <cstring>
#include <string>

#include <imgui.h>

#include "lessons/gimbal_rings.h"
#include "math/euler.h"
#include "math/quaternion.h"
#include "ui/message_line.h"
#include "ui/number_format.h"
#include "ui/orientation_input.h"
#include "ui/quaternion_calculator.h"

namespace qv {

bool draw_convention_combo(int& index) {
  const std::vector<EulerConvention>& all = all_euler_conventions();
  if (index < 0 || index >= static_cast<int>(all.size())) index = 0;
  bool changed = false;
  std::string current = all[index].name() + (all[index].intrinsic ? "  intrinsic" : "  extrinsic");
  if (ImGui::BeginCombo("convention", current.c_str())) {
    for (int i = 0; i < static_cast<int>(all.size()); ++i) {
      std::string label = all[i].name() + (all[i].intrinsic ? "  intrinsic" : "  extrinsic") +
                          (all[i].is_proper() ? ", proper Euler" : ", Tait-Bryan");
      if (ImGui::Selectable(label.c_str(), i == index)) {
        changed = i != index;
        index = i;
      }
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("uppercase: intrinsic (about the turned axes)\nlowercase: extrinsic (about the fixed axes)");
  return changed;
}

// The double cover, said where it shows: the typed -q is the rotation the fields show as q.
static std::string negated_note(const glm::dquat& typed) {
  const glm::dquat q = -typed;
  const double c[4] = {q.w, q.x, q.y, q.z};
  return "typed -q: the same rotation as q = " + format_tuple(c, 4, NumberKind::unit) +
         "; q and -q are one rotation (the unit quaternions cover the rotations twice)";
}

float orientation_text_width(float panel_width) {
  const ImGuiStyle& style = ImGui::GetStyle();
  return panel_width - 2.0f * style.WindowPadding.x - style.ScrollbarSize - 2.0f * style.FramePadding.x;
}

void draw_orientation_panel(const PanelContext& context, PanelState& state, PanelOutput& out) {
  OrientationPanelState& s = state.orientation;
  if (draw_convention_combo(state.convention_index)) state.settings_dirty = true;
  const EulerConvention& convention = all_euler_conventions()[state.convention_index];
  glm::dquat q(context.orientation);

  struct Row {
    OrientationField field;
    const char* label;
    const char* hint;
  };
  static const Row rows[] = {
      {OrientationField::quaternion, "quaternion  w, x, y, z", "normalised; type and press Enter to set it"},
      {OrientationField::axis_angle, "axis x, y, z, angle deg", "any non-zero axis; Enter sets it"},
      {OrientationField::rotation_vector, "rotation vector  rad", "the axis times the angle in radians; Enter sets it"},
      {OrientationField::euler, "Euler angles  deg", "in the convention above; Enter sets them"},
      {OrientationField::matrix, "matrix  rows", "9 numbers, row-major, acting on column vectors; Enter sets it"},
      {OrientationField::spec, "SPEC  (quatview rotation)", "any `quatview rotation` SPEC, e.g. axis:0,1,0:90"},
  };
  // Each field has the panel's whole width (its label above it): wide enough for its worst case
  // (orientation_text_width, checked by a test against number_format's widest numbers).
  ImGui::PushItemWidth(-FLT_MIN);
  if (s.typed_negated && angle_between(*s.typed_negated, q) > 1e-6) {  // something else moved the model
    s.typed_negated.reset();
    s.keep_text[static_cast<int>(OrientationField::quaternion)] = false;
    s.keep_text[static_cast<int>(OrientationField::spec)] = false;
  }
  // Within kGimbalWarningDeg of lock the Euler field's label line warns (one piece of text: a cut falls
  // after the number, never inside it).
  const EulerAngles euler = quat_to_euler(q, convention);
  const double margin_deg = gimbal_lock_margin_rad(euler.angles_rad.y, convention) * 57.29577951308232;
  const std::string lock_warning =
      margin_deg < kGimbalWarningDeg
          ? std::string("gimbal lock") + (euler.gimbal_lock ? "" : " near") + ": middle angle " +
                format_number(margin_deg, NumberKind::degrees).str() +
                "\xC2\xB0 from singular; only the sum or difference of the other two is defined"
          : std::string();
  for (const Row& row : rows) {
    int i = static_cast<int>(row.field);
    // A refusal or the -q note takes the label's line above its field: no field moves when it comes or goes.
    if (!s.error[i].empty())
      refusal_line(s.error[i]);
    else if (row.field == OrientationField::quaternion && s.typed_negated)
      message_line(negated_note(*s.typed_negated), kNoteColor);
    else if (row.field == OrientationField::euler && !lock_warning.empty())
      message_line(lock_warning, kWarningColor);
    else
      ImGui::TextDisabled("%s", row.label);
    auto& buf = s.text[static_cast<std::size_t>(i)];
    bool refused = !s.error[i].empty();
    if (refused) ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.45f, 0.12f, 0.12f, 1.0f));
    bool entered = false;
    if (row.field == OrientationField::matrix) {
      entered = ImGui::InputTextMultiline(
          "##matrix", buf.data(), buf.size(),
          ImVec2(-FLT_MIN, ImGui::GetTextLineHeight() * 3.0f + ImGui::GetStyle().FramePadding.y * 2.0f),
          ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CtrlEnterForNewLine);
    } else {
      // SPEC keeps its full precision: the field scrolls (click into it, or its tooltip shows it whole).
      ImGui::PushID(row.label);
      entered = ImGui::InputText("##field", buf.data(), buf.size(), ImGuiInputTextFlags_EnterReturnsTrue);
      ImGui::PopID();
    }
    if (refused) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) {
      if (row.field == OrientationField::spec)
        ImGui::SetTooltip("%s\n%s", row.hint, buf.data());
      else
        ImGui::SetTooltip("%s", row.hint);
    }
    if (ImGui::IsItemActivated()) {
      s.keep_text[i] = false;
      s.shown_convention[i].clear();  // once the user leaves the field, it shows the live value again
    }
    if (entered) {
      // The matrix is shown on three lines; line breaks separate rows like commas.
      std::string text(buf.data());
      for (std::size_t k = 0; k < text.size(); ++k)
        if (text[k] == '\n') text[k] = ',';
      const Expected<glm::dquat> parsed = parse_orientation_input(row.field, text, convention);
      if (parsed) {
        out.orientation = glm::quat(*parsed);
        out.orientation_step = true;
        s.error[i].clear();
        s.keep_text[i] = false;
        // -q typed: shown as typed (the fields show the w >= 0 sign), with the note below.
        const bool quaternion_text = row.field == OrientationField::quaternion ||
                                     (row.field == OrientationField::spec && text.rfind("quat:", 0) == 0);
        if (quaternion_text && glm::dot(*parsed, canonical(*parsed)) < 0.0) {
          s.typed_negated = *parsed;
          s.keep_text[i] = true;
        }
      } else {
        // The refused text stays for a look until the orientation changes (a drag, a key, another field).
        s.error[i] = parsed.error().message;
        s.keep_text[i] = true;
        s.shown[i] = glm::dquat(q);
        s.shown_convention[i] = convention.name();
      }
    }
    bool stale = s.shown[i] != glm::dquat(q) || s.shown_convention[i] != convention.name() || buf[0] == '\0';
    // A typed -q stays while it is the orientation (typed_negated, above); anything else follows the state.
    const bool kept = s.keep_text[i] && s.error[i].empty();
    if (!ImGui::IsItemActive() && !kept && stale) {
      // In step with the live orientation whenever the user is not typing here; formatted only when the
      // orientation changed, into storage kept from frame to frame.
      s.error[i].clear();
      s.keep_text[i] = false;
      s.shown[i] = glm::dquat(q);
      s.shown_convention[i] = convention.name();
      std::string& text = s.formatted;
      format_orientation_field(row.field, q, convention, text);
      if (row.field == OrientationField::matrix) {
        // Three rows on three lines: the comma after every third number becomes a line break, and the
        // space after it goes.
        int commas = 0;
        std::size_t kept = 0;
        for (std::size_t k = 0; k < text.size(); ++k) {
          char c = text[k];
          if (c == ',' && ++commas % 3 == 0) c = '\n';
          if (c == ' ' && kept > 0 && text[kept - 1] == '\n') continue;
          text[kept++] = c;
        }
        text.resize(kept);
      }
      std::strncpy(buf.data(), text.c_str(), buf.size() - 1);
      buf[buf.size() - 1] = '\0';
    }
  }

  ImGui::PopItemWidth();
  if (ImGui::Button("Copy SPEC")) {
    s.copied = orientation_spec(q);
    ImGui::SetClipboardText(s.copied.c_str());
    out.status = "copied " + s.copied;
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("quatview rotation %s", orientation_spec(q).c_str());
  ImGui::SameLine();
  if (ImGui::Button("Identity")) {
    out.orientation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    out.orientation_step = true;
  }

  draw_quaternion_calculator(q, s.calculator, out);
}

}  // namespace qv
