#include "viewer/viewer_command.h"

namespace qv {
namespace {

// In ViewerAction's order (key_bindings.h).
constexpr const char* kActionNames[] = {
    "cancel",
    "quit",
    "reset",
    "undo",
    "redo",
    "snap_canonical",
    "upright",
    "view_front",
    "view_back",
    "view_left",
    "view_right",
    "view_top",
    "view_bottom",
    "cycle_mode",
    "cycle_angle_rule",
    "cycle_surface",
    "toggle_ellipse",
    "toggle_spin",
    "cycle_frame",
    "toggle_axis_snap",
    "toggle_overlay",
    "toggle_shading",
    "cycle_camera",
    "toggle_camera_angle",
    "toggle_panels",
    "toggle_help",
    "screenshot",
    "screenshot_no_panels",
    "toggle_recording",
    "reload",
    "zoom_in",
    "zoom_out",
};
static_assert(sizeof(kActionNames) / sizeof(kActionNames[0]) == static_cast<int>(ViewerAction::zoom_out) + 1,
              "one name per ViewerAction");

template <typename... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <typename... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace

const char* command_name(const ViewerCommand& command) {
  return std::visit(Overloaded{[](const SetOrientation&) { return "orient"; },
                               [](const SelectCamera&) { return "camera"; }, [](const OpenFile&) { return "open"; },
                               [](const RunAction&) { return "action"; }, [](const ChangeSettings&) { return "set"; }},
                    command);
}

const char* name_of(ViewerAction action) { return kActionNames[static_cast<int>(action)]; }

std::optional<ViewerAction> parse_viewer_action(std::string_view name) {
  for (int i = 0; i <= static_cast<int>(ViewerAction::zoom_out); ++i)
    if (name == kActionNames[i]) return static_cast<ViewerAction>(i);
  return std::nullopt;
}

bool is_host_action(ViewerAction action) {
  switch (action) {
    case ViewerAction::toggle_recording:
    case ViewerAction::screenshot:
    case ViewerAction::screenshot_no_panels:
    case ViewerAction::quit: return true;
    default: return false;
  }
}

}  // namespace qv
