#include "ui/quaternion_space_panel.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <imgui.h>

#include "ui/interpolation_panel.h"
#include "ui/number_format.h"
#include "ui/panel_state.h"

namespace qv {
namespace {

constexpr std::size_t kMaxTrail = 4000;
const ImU32 kQColor = IM_COL32(255, 170, 60, 255);
const ImU32 kMinusQColor = IM_COL32(90, 190, 255, 255);
const ImU32 kTrailColor = IM_COL32(235, 235, 235, 230);
const ImU32 kBeltColor = IM_COL32(255, 235, 80, 255);

// The two balls on the canvas, seen from above and to the side so that all three axes show.
struct Balls {
  ImVec2 center[2];  // [0] w >= 0, [1] w <= 0
  float radius = 1.0f;
  glm::dmat3 view{1.0};
  ImVec2 at(bool upper, const glm::dvec3& v) const {
    const glm::dvec3 p = view * v;
    const ImVec2 c = center[upper ? 0 : 1];
    return {c.x + radius * static_cast<float>(p.x), c.y - radius * static_cast<float>(p.y)};
  }
};

Balls place_balls(ImVec2 origin, float width, float radius) {
  Balls b;
  b.radius = radius;
  b.center[0] = ImVec2(origin.x + 0.25f * width, origin.y + radius + ImGui::GetTextLineHeightWithSpacing());
  b.center[1] = ImVec2(origin.x + 0.75f * width, b.center[0].y);
  const glm::dquat tilt = glm::angleAxis(0.40, glm::dvec3(1, 0, 0)) * glm::angleAxis(-0.6, glm::dvec3(0, 1, 0));
  b.view = glm::mat3_cast(tilt);
  return b;
}

void draw_ball(ImDrawList* draw, const Balls& b, bool upper) {
  const ImVec2 c = b.center[upper ? 0 : 1];
  draw->AddCircleFilled(c, b.radius, IM_COL32(26, 30, 38, 255), 64);
  draw->AddCircle(c, b.radius, IM_COL32(120, 125, 140, 255), 64, 1.5f);
  // The equator (the xz circle) for depth, and the three axes in the axis colours.
  for (int k = 0; k < 48; ++k) {
    const double a0 = 2.0 * 3.14159265358979 * k / 48, a1 = 2.0 * 3.14159265358979 * (k + 1) / 48;
    draw->AddLine(b.at(upper, {std::cos(a0), 0.0, std::sin(a0)}), b.at(upper, {std::cos(a1), 0.0, std::sin(a1)}),
                  IM_COL32(70, 75, 90, 255));
  }
  const ImU32 axis_colors[3] = {IM_COL32(200, 80, 80, 200), IM_COL32(80, 190, 90, 200), IM_COL32(90, 120, 230, 200)};
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    glm::dvec3 e(0.0);
    e[a] = 1.0;
    draw->AddLine(b.at(upper, -e), b.at(upper, e), axis_colors[a], 1.0f);
    draw->AddText(b.at(upper, 1.08 * e), axis_colors[a], names[a]);
  }
  const char* title = upper ? "w >= 0" : "w <= 0";
  draw->AddText(
      ImVec2(c.x - 0.5f * ImGui::CalcTextSize(title).x, c.y - b.radius - ImGui::GetTextLineHeightWithSpacing()),
      IM_COL32(200, 200, 210, 255), title);
}

void draw_path(ImDrawList* draw, const Balls& b, const std::vector<glm::dquat>& path, ImU32 color, float thickness) {
  for (const BallSegment& s : ball_segments(path))
    draw->AddLine(b.at(s.upper, s.a), b.at(s.upper, s.b), color, thickness);
}

void draw_point(ImDrawList* draw, const Balls& b, const glm::dquat& q, ImU32 color, const char* label) {
  const BallPoint p = ball_point(q);
  const ImVec2 at = b.at(p.upper, p.v);
  draw->AddCircleFilled(at, 5.0f, color, 16);
  draw->AddCircle(at, 5.0f, IM_COL32(0, 0, 0, 255), 16, 1.0f);
  draw->AddText(ImVec2(at.x + 7.0f, at.y - 7.0f), color, label);
}

std::string quat_text(const glm::dquat& q) {
  const double c[4] = {q.w, q.x, q.y, q.z};
  return format_tuple(c, 4, NumberKind::fraction);
}

}  // namespace

void update_quaternion_space(const PanelContext& context, QuaternionSpaceState& s, PanelOutput& out) {
  const bool dragging = context.trackball_status.dragging;
  if (dragging && !s.was_dragging) s.drag_trail.clear();  // a new drag
  if (dragging) {
    const glm::dquat q(context.orientation);
    if ((s.drag_trail.empty() || s.drag_trail.back() != q) && s.drag_trail.size() < kMaxTrail)
      s.drag_trail.push_back(q);
    s.belt.playing = false;  // the user takes over
  }
  s.was_dragging = dragging;
  if (s.belt.playing && advance_belt_trick(s.belt, context.dt_s)) {
    out.orientation = glm::quat(belt_trick_orientation(s.belt.start, s.belt.axis, s.belt.phi_deg));
    out.orientation_step = false;
    out.animating = true;
  }
}

void draw_quaternion_space_panel(const PanelContext& context, PanelState& state, PanelOutput& out) {
  QuaternionSpaceState& s = state.quaternion_space;
  const glm::dquat q(context.orientation);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled(
      "S3 as two balls glued along their surfaces: left w >= 0, right w <= 0, each point drawn at "
      "its x, y, z; q and -q are one rotation");
  ImGui::PopTextWrapPos();

  const float width = ImGui::GetContentRegionAvail().x;
  const float radius = std::max(20.0f, std::min(0.25f * width - 6.0f, 110.0f));
  const float height = 2.0f * radius + 1.6f * ImGui::GetTextLineHeightWithSpacing();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("s3", ImVec2(width, height));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const Balls balls = place_balls(origin, width, radius);
  draw_ball(draw, balls, true);
  draw_ball(draw, balls, false);
  const InterpolationPanelState& interp = state.interpolation;
  if (s.show_paths) {
    for (int m = 0; m < kInterpolationMethodCount; ++m)
      draw_path(draw, balls, method_path(static_cast<InterpolationMethod>(m), interp.setup, 48),
                interpolation_method_colors()[static_cast<std::size_t>(m)], 1.5f);
  }
  draw_path(draw, balls, s.drag_trail, kTrailColor, 2.0f);
  if (s.belt.playing || s.belt.phi_deg > 0.0) {
    std::vector<glm::dquat> belt_path;
    for (int k = 0; k <= 96; ++k)
      belt_path.push_back(belt_trick_orientation(s.belt.start, s.belt.axis, s.belt.phi_deg * k / 96.0));
    draw_path(draw, balls, belt_path, kBeltColor, 2.5f);
  }
  draw_point(draw, balls, -q, kMinusQColor, "-q");
  draw_point(draw, balls, q, kQColor, "q");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("a point on a ball's surface (w = 0) is the same point of S3 as the same point of the other's");

  ImGui::TextColored(ImVec4(1.0f, 0.67f, 0.24f, 1.0f), "q  %s", quat_text(q).c_str());
  ImGui::TextColored(ImVec4(0.35f, 0.75f, 1.0f, 1.0f), "-q %s", quat_text(-q).c_str());
  ImGui::Checkbox("interpolation paths", &s.show_paths);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("each method of the Interpolation panel from 1 to 2, in its colour; white: the drag");

  // --- The belt trick ---
  if (ImGui::Button(s.belt.playing ? "Stop" : "720 deg belt trick")) {
    if (s.belt.playing) {
      s.belt.playing = false;
    } else {
      s.belt.start = q;
      s.belt.phi_deg = 0.0;
      s.belt.playing = true;
      out.animating = true;  // the next frame must come without an event to start the turn
    }
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("turn the model twice about the view's vertical, watching q");
  if (s.belt.playing || s.belt.phi_deg > 0.0) {
    ImGui::SameLine();
    ImGui::Text("turned %s deg", format_number(s.belt.phi_deg, NumberKind::whole).c_str());
    const char* where = s.belt.phi_deg >= 720.0   ? "720: back where it started, and q is the start's q again"
                        : s.belt.phi_deg >= 360.0 ? "past 360: the model looked as at the start at 360, but q was -q0"
                                                  : "0 to 360: q travels to the other ball";
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", where);
    ImGui::PopTextWrapPos();
  }
}

}  // namespace qv
