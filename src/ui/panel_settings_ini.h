// panel_settings_ini.h: the panel choices kept between runs, in imgui.ini beside ImGui's window layout,
// as one "[quatview][Panels]" entry of key=value lines: the Euler convention, the interpolation method,
// orientations 1 and 2, the comparison mode, the gimbal rings toggle, preset, four-gimbal mode and
// animation triples, the drift settings, the recent files (absolute), the F12/F9 folder when one was
// chosen, the narrow layout's open tab and the Arbitrary axis demo (on or off, pivot point, direction,
// angle, animation, shader form; the window moves the pivot to the centre of each model it opens,
// `render --ui --panels` keeps it).
// Unknown keys and bad values are skipped (an old or hand-edited file never breaks the viewer).
#pragma once

#include <string>
#include <string_view>

#include "ui/panel_state.h"

namespace qv {

// The entry's lines ("key=value\n" each), without the "[quatview][Panels]" header.
std::string format_panel_settings(const PanelState& state, const AxisDemoSettings& axis_demo);
// One line of the entry; returns false when it was skipped (unknown key or unusable value).
bool read_panel_setting_line(PanelState& state, AxisDemoSettings& axis_demo, std::string_view line);

// What the handler reads into and writes from. Its owner keeps it as long as the ImGui context (ImGuiLayer
// holds one beside the context it makes).
struct PanelSettingsBinding {
  PanelState* panels = nullptr;
  AxisDemoSettings* axis_demo = nullptr;
};

// Registers the handler with the current ImGui context, once (later calls do nothing). Call before the
// first ImGui::NewFrame, which is when ImGui reads the ini file; the binding and what it points to must
// outlive the context.
void register_panel_settings_handler(PanelSettingsBinding* binding);

}  // namespace qv
