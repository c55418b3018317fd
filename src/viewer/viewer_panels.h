// viewer_panels.h: the viewer's Dear ImGui windows for one frame (between ImGuiLayer::begin_frame and
// end_frame): the panels, the help overlay and the status line. What the panels ask of the viewer (a typed
// orientation, Undo, Reset, a camera, a file, a setting) comes back as typed commands (viewer_command.h),
// which the host records and hands to Viewer::run, so they are recorded and replayed the same way.
#pragma once

#include <functional>
#include <vector>

#include "viewer/viewer.h"
#include "viewer/viewer_command.h"

namespace qv {

// The panels' commands are appended to `commands`; the host runs them (the viewer is unchanged by them).
void draw_viewer_panels(Viewer& viewer, float dt_s, std::vector<ViewerCommand>& commands);

// What the panels asked this frame (`out`, and the Model panel's interactive-frames checkbox, which edits
// the viewer's settings in place: it is put back to interactive_frames_before and asked for), appended to
// `commands` as typed commands: Undo is RunAction{undo}, camera N one SelectCamera, a typed value its
// exact quaternion. No ImGui call.
void panel_commands(Viewer& viewer, const PanelContext& context, const PanelOutput& out, bool interactive_frames_before,
                    std::vector<ViewerCommand>& commands);

// The host's side of one frame's UI pass.
struct PanelPassHooks {
  std::function<void(float dt_s)> begin_frame;    // ImGui's NewFrame (with the backends)
  std::function<void()> discard_frame;            // ImGui::EndFrame: the pass is drawn again
  std::function<void(const ViewerCommand&)> run;  // the host's own entry (records, then Viewer::run)
};

// One frame's UI pass, left open for the host to Render: the panels, then what they ask handed to
// `hooks.run`. When they asked anything, the pass runs again with the new state (no new input), so a
// typed orientation shows in every field of the frame that applies it. `commands` is scratch storage
// kept by the host (no allocation in a steady frame).
void run_panel_pass(Viewer& viewer, float dt_s, const PanelPassHooks& hooks, std::vector<ViewerCommand>& commands);

}  // namespace qv
