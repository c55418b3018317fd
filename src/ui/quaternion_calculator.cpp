#include "ui/quaternion_calculator.h"

#include <cstdio>
#include <cstring>

#include <imgui.h>

#include "math/quaternion_algebra.h"
#include "math/rotation_spec.h"
#include "ui/number_format.h"

namespace qv {
namespace {

// A quaternion as the lecture writes it: the unit's token (1, -k, ...) or w + xi + yj + zk, rounded as
// the panel rounds numbers (world: 4 significant digits; |x| < 1e-12 is 0).
std::string written(const glm::dquat& q) {
  const std::string token = unit_quaternion_token(q);
  if (!token.empty()) return token;
  std::string out;
  append_number(out, q.w, NumberKind::world);
  const double parts[3] = {q.x, q.y, q.z};
  const char* units[3] = {"i", "j", "k"};
  for (int n = 0; n < 3; ++n) {
    std::string v;
    append_number(v, std::abs(parts[n]), NumberKind::world);
    out += (parts[n] < 0.0 && v != "0") ? " - " : " + ";
    out += v + units[n];
  }
  return out;
}

}  // namespace

std::vector<std::string> calculator_tokens(const std::string& text) {
  std::vector<std::string> tokens;
  std::string token;
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\n') {
      if (!token.empty()) tokens.push_back(token);
      token.clear();
    } else {
      token += c;
    }
  }
  if (!token.empty()) tokens.push_back(token);
  return tokens;
}

void evaluate_calculator(QuaternionCalculatorState& s) {
  const std::vector<QuaternionOperationInfo>& ops = quaternion_operations();
  if (s.operation < 0 || s.operation >= static_cast<int>(ops.size())) s.operation = 0;
  const QuaternionOperationInfo& info = ops[static_cast<std::size_t>(s.operation)];
  s.evaluated_for = std::string(info.name) + " " + s.operands.data();
  s.unit_result = false;
  const Expected<QuaternionResult> r = evaluate_quaternion_operation(info, calculator_tokens(s.operands.data()));
  if (!r) {
    s.refused = true;
    s.result = r.error().message;
    return;
  }
  s.refused = false;
  s.value = r->value;
  if (r->is_scalar) {
    s.result = "= " + format_number(r->value.w, NumberKind::world).str();
    return;
  }
  s.result.clear();
  // The running product after each factor, then the result.
  for (std::size_t n = 1; n + 1 < r->partial_products.size(); ++n)
    s.result += "after " + std::to_string(n + 1) + " factors: " + written(r->partial_products[n]) + "\n";
  s.result += "= " + written(r->value);
  s.unit_result = require_unit_quaternion(r->value, "result").has_value();
}

void draw_quaternion_calculator(const glm::dquat& current, QuaternionCalculatorState& s, PanelOutput& out) {
  if (!ImGui::CollapsingHeader("Quaternion algebra")) return;
  const std::vector<QuaternionOperationInfo>& ops = quaternion_operations();
  if (s.operation < 0 || s.operation >= static_cast<int>(ops.size())) s.operation = 0;
  if (ImGui::BeginCombo("operation", ops[static_cast<std::size_t>(s.operation)].name)) {
    for (int n = 0; n < static_cast<int>(ops.size()); ++n)
      if (ImGui::Selectable(ops[static_cast<std::size_t>(n)].name, n == s.operation)) s.operation = n;
    ImGui::EndCombo();
  }
  const QuaternionOperationInfo& info = ops[static_cast<std::size_t>(s.operation)];
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("%s %s: %s", info.name, info.operands, info.formula);
  ImGui::PopTextWrapPos();
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::InputTextWithHint("##operands", "i j k, quat:1,2,3,4, ...", s.operands.data(), s.operands.size());
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("tokens separated by spaces: 1 i j k -1 -i -j -k quat:w,x,y,z (any length)");
  if (ImGui::SmallButton("append current")) {
    const std::string token = " " + format_quat_spec(current);
    const std::size_t used = std::strlen(s.operands.data());
    if (used + token.size() < s.operands.size()) std::memcpy(s.operands.data() + used, token.c_str(), token.size() + 1);
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("append the orientation's quaternion as a factor");
  if (s.evaluated_for != std::string(info.name) + " " + s.operands.data()) evaluate_calculator(s);
  ImGui::PushTextWrapPos(0.0f);
  if (s.refused)
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "refused: %s", s.result.c_str());
  else
    ImGui::TextUnformatted(s.result.c_str());
  ImGui::PopTextWrapPos();
  if (s.unit_result) {
    if (ImGui::SmallButton("set as orientation")) {
      out.orientation = glm::quat(s.value);
      out.orientation_step = true;
    }
  }
}

}  // namespace qv
