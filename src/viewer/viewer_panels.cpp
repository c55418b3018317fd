#include "viewer/viewer_panels.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "math/quaternion.h"

#include "ui/gimbal_panel.h"
#include "ui/number_format.h"
#include "ui/panels.h"
#include "viewer/empty_scene_text.h"
#include "viewer/key_bindings.h"

namespace qv {
namespace {

ImVec2 rect_centre(const ScreenRect& r) { return ImVec2(r.x + 0.5f * r.w, r.y + 0.5f * r.h); }

void draw_help(Viewer& viewer, const ScreenRect& view) {
  ImGui::SetNextWindowPos(rect_centre(view), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  bool open = true;
  if (ImGui::Begin("Keys and mouse", &open, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("Left drag: rotate   Shift+left drag: rotate about one axis   Right/middle drag: pan");
    ImGui::TextUnformatted("Wheel: zoom   Double-click: rotation centre at the picked point   Drop a file: open");
    ImGui::TextDisabled("Letter, digit, + and - keys act with the pointer over the view, not over a panel;");
    ImGui::TextDisabled("4 or more less than 0.1 s apart are typing and none acts. Ctrl, F-keys, Esc, Tab: anywhere.");
    ImGui::Separator();
    if (ImGui::BeginTable("keys", 3, ImGuiTableFlags_RowBg)) {
      ImGui::TableSetupColumn("key");
      ImGui::TableSetupColumn("does");
      ImGui::TableSetupColumn("now");
      ImGui::TableHeadersRow();
      for (const KeyBinding& b : key_bindings()) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(b.label);
        ImGui::TableSetColumnIndex(1);
        ImGui::TextUnformatted(b.description);
        ImGui::TableSetColumnIndex(2);
        const std::string state = b.action == ViewerAction::toggle_help ? "" : viewer.action_state(b.action);
        if (!state.empty()) ImGui::TextColored(ImVec4(0.55f, 0.85f, 1.0f, 1.0f), "%s", state.c_str());
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
  if (!open) viewer.settings().show_help = false;
}

constexpr ImGuiWindowFlags kOverlayFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                           ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                           ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoInputs;

// The status line along the bottom: the modes on the left, the frame time on the right; it stays when
// the panels are hidden.
void draw_status_line(Viewer& viewer, const ScreenRect& r) {
  if (r.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h), ImGuiCond_Always);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(ImGui::GetStyle().FramePadding.x, 0.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  ImGuiWindowFlags flags =
      (kOverlayFlags & ~ImGuiWindowFlags_AlwaysAutoResize) | ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("##status", nullptr, flags)) {
    const float text_y = 0.5f * (r.h - ImGui::GetFontSize());
    char ms[64];  // what WindowSession::end_frame measures: the last frame's work, its first event to the swap
    std::snprintf(ms, sizeof ms, "last frame %s ms, input to swap",
                  format_number(viewer.frame_ms(), NumberKind::milliseconds).c_str());
    const float ms_w = ImGui::CalcTextSize(ms).x;
    ImGui::SetCursorPos(ImVec2(ImGui::GetStyle().FramePadding.x, text_y));
    // Made again only when a setting it shows changes: a steady frame allocates nothing.
    const TrackballSettings& s = viewer.trackball().settings();
    const float key[] = {float(s.mode),      float(s.surface), float(s.angle),
                         float(s.ball),      float(s.frame),   float(s.spin),
                         s.spin_half_life_s, s.snap_deg,       float(viewer.settings().orbit_camera)};
    static thread_local std::string modes;
    static thread_local std::array<float, 9> modes_key{};
    static thread_local bool made = false;
    if (!made || !std::equal(std::begin(key), std::end(key), modes_key.begin())) {
      std::copy(std::begin(key), std::end(key), modes_key.begin());
      modes = viewer.mode_line();
      made = true;
    }
    ImGui::PushClipRect(ImVec2(r.x, r.y),
                        ImVec2(r.right() - ms_w - 2.0f * ImGui::GetStyle().FramePadding.x, r.bottom()), true);
    ImGui::TextUnformatted(modes.c_str());
    ImGui::PopClipRect();
    if (viewer.loading()) {
      ImGui::SameLine();
      ImGui::ProgressBar(viewer.loading_progress(), ImVec2(120.0f * (ImGui::GetFontSize() / 13.0f), 0.0f), "loading");
    }
    ImGui::SetCursorPos(ImVec2(r.w - ms_w - ImGui::GetStyle().FramePadding.x, text_y));
    ImGui::TextDisabled("%s", ms);
  }
  ImGui::End();
  ImGui::PopStyleVar(3);
}

// A message window sized from its text, not auto-sized: ImGui hides an auto-sizing window in the frame
// it first appears (it measures it), and an idle window draws no second frame to show it.
void message_window(const char* id, ImVec2 pos, ImVec2 pivot, const char* text, float wrap_width, float alpha) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const ImVec2 size = ImGui::CalcTextSize(text, nullptr, false, wrap_width);
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always, pivot);
  ImGui::SetNextWindowSize(ImVec2(size.x + 2.0f * style.WindowPadding.x + 1.0f, size.y + 2.0f * style.WindowPadding.y),
                           ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(alpha);
  if (ImGui::Begin(id, nullptr, kOverlayFlags & ~ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + wrap_width);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
}

// Messages on the view: what a toggle key just set (top centre), the last notice or error (bottom left,
// wrapped to the view), and "H: keys" until the first input (top left).
void draw_view_messages(Viewer& viewer, const ScreenRect& view) {
  if (view.w < 40.0f || view.h < 40.0f) return;
  const float pad = 8.0f * (ImGui::GetFontSize() / 13.0f);
  const float wrap = std::max(view.w - 4.0f * pad, 20.0f);
  if (!viewer.flash().empty())
    message_window("##flash", ImVec2(view.x + 0.5f * view.w, view.y + pad), ImVec2(0.5f, 0.0f), viewer.flash().c_str(),
                   wrap, 0.8f);
  if (!viewer.status().empty())
    message_window("##notice", ImVec2(view.x + pad, view.bottom() - pad), ImVec2(0.0f, 1.0f), viewer.status().c_str(),
                   wrap, 0.6f);
  if (!viewer.had_input())
    message_window("##hint", ImVec2(view.x + pad, view.y + pad), ImVec2(0.0f, 0.0f), "H: keys", wrap, 0.6f);
  if (viewer.has_model() && !viewer.loading()) {
    const std::string empty = empty_scene_text(viewer.model_summary());  // where the model would be
    if (!empty.empty())
      message_window("##empty", rect_centre(view), ImVec2(0.5f, 0.5f), empty.c_str(), std::min(wrap, 420.0f), 0.8f);
  }
}

// The panels' labels (ring names, comparison rows and columns) at their scene points, over the 3D view
// and under the panels, clipped to the view.
void draw_scene_labels(const Viewer& viewer, const std::vector<SceneLabel>& labels, const ScreenRect& view) {
  if (labels.empty() || view.empty()) return;
  const CameraView camera = viewer.camera_for(view);
  const glm::mat4 to_clip = camera.projection * camera.view;
  ImDrawList* list = ImGui::GetBackgroundDrawList();
  list->PushClipRect(ImVec2(view.x, view.y), ImVec2(view.right(), view.bottom()), true);
  for (const SceneLabel& label : labels) {
    glm::vec4 clip = to_clip * glm::vec4(label.at, 1.0f);
    if (!(clip.w > 0.0f)) continue;
    glm::vec2 ndc = glm::vec2(clip) / clip.w;
    ImVec2 at(view.x + (ndc.x * 0.5f + 0.5f) * view.w, view.y + (0.5f - ndc.y * 0.5f) * view.h);
    ImVec2 size = ImGui::CalcTextSize(label.text.c_str());
    ImVec2 pos(at.x - label.anchor.x * size.x, at.y - label.anchor.y * size.y);
    // Keep it whole inside the view (a label of an outer ring near the edge).
    pos.x = std::clamp(pos.x, view.x + 2.0f, std::max(view.x + 2.0f, view.right() - size.x - 2.0f));
    pos.y = std::clamp(pos.y, view.y + 2.0f, std::max(view.y + 2.0f, view.bottom() - size.y - 2.0f));
    list->AddRectFilled(ImVec2(pos.x - 2.0f, pos.y - 1.0f), ImVec2(pos.x + size.x + 2.0f, pos.y + size.y + 1.0f),
                        IM_COL32(20, 22, 26, 170), 2.0f);
    list->AddText(pos,
                  ImGui::ColorConvertFloat4ToU32(ImVec4(label.color.r, label.color.g, label.color.b, label.color.a)),
                  label.text.c_str());
  }
  list->PopClipRect();
}

// --- The panels: the viewer's state in, the panels' requests carried out ---

// Refills `c` in place: assigning into the same strings and vectors reuses their storage.
void fill_panel_context(Viewer& viewer, float dt_s, PanelContext& c) {
  const Trackball& tb = viewer.trackball();
  c.orientation = tb.orientation();
  c.trackball = tb.settings();
  TrackballStatus& st = c.trackball_status;
  st.dragging = tb.dragging();
  st.spinning = tb.spinning();
  st.snapping = tb.snapping();
  st.spin_speed_deg_s = glm::degrees(tb.spin_speed_rad_s());
  st.undo_depth = tb.undo_depth();
  st.redo_depth = tb.redo_depth();
  DragOverlay drag = tb.drag_overlay();
  st.axis_locked = drag.active && drag.axis_locked;
  st.constrained = drag.constrained;
  st.axis_camera = drag.axis_camera;
  st.reference = tb.back_transformed_reference();
  st.camera_unturned = viewer.view_tilt() == glm::quat(1.0f, 0.0f, 0.0f, 0.0f) && viewer.camera_state().file_camera < 0;
  c.viewer = &viewer.settings();
  c.last_drag = viewer.last_drag() ? &*viewer.last_drag() : nullptr;

  ModelInfo& m = c.model;
  const ModelSummary& summary = viewer.model_summary();
  const Bounds& bounds = viewer.model_bounds();
  if (viewer.has_model())
    m.path = viewer.model_path();
  else
    m.path.clear();
  m.container = summary.container;
  m.vertex_count = summary.vertex_count;
  m.triangle_count = summary.triangle_count;
  m.mesh_count = summary.mesh_count;
  m.primitive_count = summary.primitive_count;
  m.material_count = summary.material_count;
  m.texture_count = summary.texture_count;
  m.bounds_min = bounds.min;
  m.bounds_max = bounds.max;
  m.center = bounds.center;
  m.radius = bounds.radius > 0.0f ? bounds.radius : 1.0f;
  m.warnings = viewer.model_warnings();
  m.level_triangles.assign(viewer.level_triangles().begin(), viewer.level_triangles().end());
  m.levels_pending = viewer.levels_pending();
  m.levels_note = viewer.levels_note();
  // The placed cameras in file order; the index in this list is what the panel hands back. Their labels
  // are made when the model changes, not every frame (a steady frame allocates nothing).
  const bool new_cameras = m.cameras_path != m.path || m.cameras_in_file != summary.cameras.size();
  if (new_cameras) {
    m.cameras.clear();
    for (std::size_t i = 0; i < summary.cameras.size(); ++i) {
      const CameraSummary& camera = summary.cameras[i];
      if (camera.placed)
        m.cameras.push_back((camera.name.empty() ? "camera " + std::to_string(i) : camera.name) + " (" + camera.type +
                            ")");
    }
    m.cameras_path = m.path;
    m.cameras_in_file = summary.cameras.size();
  }
  m.active_camera = -1;
  for (std::size_t i = 0, placed = 0; i < summary.cameras.size(); ++i) {
    if (!summary.cameras[i].placed) continue;
    if (viewer.camera_state().file_camera == int(i)) m.active_camera = int(placed);
    ++placed;
  }
  m.status = viewer.status();
  m.loading = viewer.loading();
  m.loading_progress = viewer.loading_progress();
  c.pivot = viewer.pivot();
  c.dt_s = dt_s;
  c.frame_ms = viewer.frame_ms();
  c.content_scale = viewer.settings().content_scale;
}

}  // namespace

void panel_commands(Viewer& viewer, const PanelContext& context, const PanelOutput& out, bool interactive_frames_before,
                    std::vector<ViewerCommand>& commands) {
  Trackball& tb = viewer.trackball();
  ViewerSettings& settings = viewer.settings();
  // The Model panel's checkbox edits the viewer's settings in place: put it back and ask for it.
  const SettingValues now{tb.settings(), interactive_frames_before, settings.camera_angle};
  SettingValues asked{out.trackball_changed ? context.trackball : tb.settings(), settings.interactive_frames,
                      out.camera_angle.value_or(settings.camera_angle)};
  settings.interactive_frames = interactive_frames_before;
  SettingsChange change = change_between(now, asked);
  // While the ball follows the model the viewer sets its radius every frame; a panel's copy of it is stale.
  if (settings.ball_follows_model) change.fields &= ~setting_bit("radius_fraction");
  if (change.fields) commands.push_back(ChangeSettings{change});
  if (out.orientation && angle_between(*out.orientation, tb.orientation()) > 0.0f)
    commands.push_back(SetOrientation{*out.orientation, out.orientation_step});
  using A = ViewerAction;
  const std::pair<bool, A> actions[] = {{out.undo, A::undo},       {out.redo, A::redo},
                                        {out.reset, A::reset},     {out.snap, A::snap_canonical},
                                        {out.upright, A::upright}, {out.reload, A::reload}};
  for (const auto& [asked_for, action] : actions)
    if (asked_for) commands.push_back(RunAction{action});
  if (out.camera) {
    // The panel counts the placed cameras; the viewer names a camera by its index in the file.
    const std::vector<CameraSummary>& cameras = viewer.model_summary().cameras;
    int file_camera = -1;
    for (int i = 0, placed = 0; i < int(cameras.size()) && *out.camera >= 0; ++i) {
      if (!cameras[std::size_t(i)].placed) continue;
      if (placed++ == *out.camera) file_camera = i;
    }
    if (file_camera != viewer.camera_state().file_camera) commands.push_back(SelectCamera{file_camera});
  }
  if (out.open_path) commands.push_back(OpenFile{*out.open_path});
}

namespace {

void apply_panel_output(Viewer& viewer, PanelOutput& out) {
  if (!out.status.empty()) viewer.set_status(out.status);

  // The lines are in the scene with the object turned (world_lines() is drawn without the orbit).
  viewer.world_lines().clear();  // the lines of a frame that was not drawn are stale
  for (const WorldSegment& s : out.lines) viewer.world_lines().segment(s.a, s.b, s.color);
  // Steady rings and ghosts must not keep the window redrawing: only a change makes the picture stale.
  PanelState& state = viewer.panel_state();
  bool scene_changed = out.lines != state.last_lines || out.ghosts != state.last_ghosts ||
                       out.rings != state.last_rings || out.labels != state.last_labels ||
                       out.hide_model != state.last_hide_model;
  state.last_lines = out.lines;
  state.last_ghosts = out.ghosts;
  state.last_rings = out.rings;
  state.last_labels = out.labels;
  state.last_hide_model = out.hide_model;
  viewer.ghosts().swap(out.ghosts);  // swap, not move: both buffers stay allocated for the next frames
  viewer.rings().swap(out.rings);
  viewer.set_hide_model(out.hide_model);
  viewer.set_view_tilt(panel_view_tilt(out, viewer.settings().camera_angle));
  viewer.set_model_frame(out.model_frame);
  if (out.animating) viewer.request_animation_frame();
  if (scene_changed) viewer.mark_dirty();
}

}  // namespace

void draw_viewer_panels(Viewer& viewer, float dt_s, std::vector<ViewerCommand>& commands) {
  PanelContext& context = viewer.panel_context();
  fill_panel_context(viewer, dt_s, context);
  PanelOutput& out = viewer.panel_output();
  out.clear();
  const bool interactive_frames = viewer.settings().interactive_frames;
  // The panels lay the window out whether or not they show (Tab keeps the status line and the scene).
  draw_panels(context, viewer.panel_state(), out);
  const ViewLayout& layout = viewer.panel_state().panel_layout.layout;
  viewer.set_viewport(layout.viewport);
  draw_scene_labels(viewer, out.labels, layout.viewport);
  panel_commands(viewer, context, out, interactive_frames, commands);
  apply_panel_output(viewer, out);
  if (layout.view_alone) return;  // too small a window: the view alone
  draw_status_line(viewer, layout.status);
  draw_view_messages(viewer, layout.viewport);
  if (viewer.settings().show_help) draw_help(viewer, layout.viewport);
}

void run_panel_pass(Viewer& viewer, float dt_s, const PanelPassHooks& hooks, std::vector<ViewerCommand>& commands) {
  for (int pass = 0; pass < 2; ++pass) {
    const float dt = pass == 0 ? dt_s : 0.0f;
    hooks.begin_frame(dt);
    commands.clear();
    draw_viewer_panels(viewer, dt, commands);
    if (commands.empty()) return;
    for (const ViewerCommand& c : commands) hooks.run(c);
    if (pass == 0) hooks.discard_frame();
  }
}

}  // namespace qv
