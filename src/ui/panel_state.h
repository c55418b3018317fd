// panel_state.h: the panels' own state that outlives a frame: typed text, the chosen Euler convention,
// the interpolation keys and player, the drift run, recent files. The viewer owns one; the panel
// choices worth keeping are written to imgui.ini (panel_settings_ini.h) next to ImGui's window layout.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "lessons/drift_experiment.h"
#include "lessons/euler_demo.h"
#include "lessons/gimbal_presets.h"
#include "lessons/interpolation_player.h"
#include "lessons/world_segment.h"
#include "ui/lab_section.h"
#include "ui/panel_layout.h"
#include "ui/quaternion_calculator.h"
#include "ui/quaternion_space_panel.h"
#include "ui/trackball_lessons.h"
#include "ui/viewer_settings.h"

namespace qv {

enum class CompareMode { off, side_by_side, strips };

struct OrientationPanelState {
  static constexpr int kFields = 6;                   // OrientationField values
  std::array<std::array<char, 512>, kFields> text{};  // the edit buffers
  std::array<bool, kFields> keep_text{};              // show the refused text until the field is edited again
  std::array<std::string, kFields> error;             // the last refusal per field
  std::string copied;                                 // the last SPEC put on the clipboard
  std::string formatted;                              // scratch for the live text, kept to reuse its storage
  std::array<glm::dquat, kFields> shown{};            // the orientation each field's text was made from
  std::array<std::string, kFields> shown_convention;  // ... and the Euler convention
  // A typed quaternion with the other sign than the one shown (-q): kept as typed, with a note, while it
  // is the orientation.
  std::optional<glm::dquat> typed_negated;
  QuaternionCalculatorState calculator;
};

struct GimbalPanelState {
  bool show_rings = false;                               // off by default: the rings crowd the default view
  GimbalPresetKind preset = GimbalPresetKind::aircraft;  // the lecture's EulerAnglesViz demo
  bool lecture_frame = true;   // show the model on the lecture's axes (nose y, up z) while the panel is open
  bool four_gimbals = false;   // three and four gimbals side by side on the same orientation
  double redundant_rad = 0.0;  // the fourth gimbal's last angle (kept where it is free)
  EulerDemo demo;              // orientations 1 and 2, speed, the player
  glm::dvec3 angles_deg{0.0};  // the sliders, in the preset's convention (kept, so a locked pose keeps its split)
  glm::quat shown{1.0f, 0.0f, 0.0f, 0.0f};  // the orientation the sliders were last in step with
  bool synced = false;
};

struct InterpolationPanelState {
  InterpolationSetup setup;  // convention: copied from the panel's convention each frame
  InterpolationMethod method = InterpolationMethod::slerp;
  InterpolationPlayer player;
  CompareMode compare = CompareMode::off;
  int strip_samples = 5;                                // orientations per strip, 2 .. 9
  bool drives_model = false;                            // play or scrub moved the model since the last drag
  std::array<std::array<char, 256>, 2> control_text{};  // the Bezier controls' SPEC fields
  std::string control_error;                            // the last refused control SPEC
};

struct AxisPanelState {
  glm::vec3 point_edit{0.0f};  // the typed values, taken once they are usable
  glm::vec3 direction_edit{0.0f, 1.0f, 0.0f};
  bool editing = false;
  std::string error;
};

struct BasisPanelState {
  glm::vec3 point{0.0f};            // p_xyz: world units from the rotation centre
  bool point_set = false;           // until typed or picked: a point at a fixed spot of the model's size
  bool draw_axes = true;            // u, v, w and the point's path along them, while the panel is open
  std::array<glm::vec3, 3> rows{};  // the typed matrix, row by row
  bool rows_set = false;            // until typed: the current orientation's matrix
};

struct DriftPanelState {
  DriftSettings settings;
  DriftSeries series;  // empty until run
  bool ran = false;
  std::string error;
};

struct ModelPanelState {
  std::array<char, 1024> path{};    // the "open" field
  std::vector<std::string> recent;  // newest first, absolute
  std::string last_added;           // the path last put on the recent list
  // Where F12 screenshots and F9 recordings go (absolute): the folder chosen in the panel (kept in
  // imgui.ini), or when none is, the default the host found (fileio/desktop_folders.h); see
  // output_folder_in_use (model_panel.h).
  std::string output_folder;
  std::string default_output_folder;
  std::array<char, 1024> output_field{};  // the folder field's text; shows the folder unless being edited
};

struct PanelState {
  int convention_index = 0;  // into all_euler_conventions(); shared by every panel
  TrackballLessonState trackball_lessons;
  LabSectionState lab;
  OrientationPanelState orientation;
  GimbalPanelState gimbal;
  InterpolationPanelState interpolation;
  QuaternionSpaceState quaternion_space;
  AxisPanelState axis;
  BasisPanelState basis;
  DriftPanelState drift;
  ModelPanelState model;
  PanelLayoutState panel_layout;  // which panels are open, their measured heights, this frame's layout
  bool settings_dirty = false;    // something imgui.ini keeps changed: save it
  // What imgui.ini kept when last saved, of what changes outside the panels' own widgets too (a pick, a
  // model opening): a difference marks the settings dirty.
  AxisDemoSettings saved_axis_demo;
  int saved_narrow_open = -1;
  // What the panels put in the scene last frame: the host redraws only when this changes.
  std::vector<WorldSegment> last_lines;
  std::vector<GhostCopy> last_ghosts;
  std::vector<SceneRing> last_rings;
  std::vector<SceneLabel> last_labels;
  bool last_hide_model = false;
};

}  // namespace qv
