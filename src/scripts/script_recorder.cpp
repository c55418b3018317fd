#include "scripts/script_recorder.h"

#include <algorithm>

#include "viewer/key_bindings.h"

namespace qv {
namespace {

// Keys whose action belongs to the host, not to what the viewer shows: a replay has no use for them.
bool is_host_key(const InputEvent& e) {
  const KeyBinding* b = find_binding(e.key, e.mods);
  return b && is_host_action(b->action);
}

SettingsChange without_radius(SettingsChange change) {
  change.fields &= ~setting_bit("radius_fraction");
  return change;
}

}  // namespace

double ScriptRecorder::since_start(double t_s) const {
  // Host clocks are monotonic, but a script must never go back even by rounding.
  double t = std::max(0.0, t_s - start_s_);
  return script_.events.empty() ? t : std::max(t, script_.events.back().t_s);
}

void ScriptRecorder::start(glm::ivec2 window_size, const SettingValues& settings, bool ball_follows_model, double t_s) {
  recording_ = true;
  std::fill(std::begin(buttons_down_), std::end(buttons_down_), false);
  start_s_ = t_s;
  script_ = {};
  ScriptEvent size;
  size.kind = ScriptEvent::Kind::size;
  size.size = glm::max(window_size, glm::ivec2(1));
  script_.events.push_back(size);
  const SettingsChange all = change_all(settings);
  script_.events.push_back(script_event(ChangeSettings{ball_follows_model ? without_radius(all) : all}, 0.0));
  has_view_ = false;
}

void ScriptRecorder::record_view(glm::vec4 viewport, const glm::quat& tilt, double t_s) {
  if (!recording_ || (has_view_ && viewport == last_viewport_ && tilt == last_tilt_)) return;
  has_view_ = true;
  last_viewport_ = viewport;
  last_tilt_ = tilt;
  ScriptEvent view;
  view.kind = ScriptEvent::Kind::view;
  view.t_s = since_start(t_s);
  view.viewport = viewport;
  view.tilt = tilt;
  script_.events.push_back(view);
}

void ScriptRecorder::record(const ViewerCommand& command, double t_s) {
  if (!recording_) return;
  if (const auto* run = std::get_if<RunAction>(&command); run && is_host_action(run->action)) return;
  script_.events.push_back(script_event(command, since_start(t_s)));
}

void ScriptRecorder::record(const InputEvent& e, bool ui_captured) {
  if (!recording_) return;
  using T = InputEvent::Type;
  bool& down = buttons_down_[static_cast<int>(e.button)];
  switch (e.type) {
    case T::press:
      if (ui_captured || down) return;
      down = true;
      break;
    case T::release:
      if (!down) return;  // its press went to a panel
      down = false;
      break;
    case T::move:
      if (std::none_of(std::begin(buttons_down_), std::end(buttons_down_), [](bool b) { return b; })) return;
      break;
    case T::scroll:
    case T::key:
      if (ui_captured || (e.type == T::key && is_host_key(e))) return;
      break;
    case T::drop:
    case T::resize: break;
  }
  ScriptEvent out = script_event(e);
  out.t_s = out.input.time_s = since_start(e.time_s);
  script_.events.push_back(out);
}

EventScript ScriptRecorder::stop(double t_s) {
  const double t = since_start(t_s);
  // A script must pair its presses: end each drag where the pointer last was.
  for (int b = 0; b < 3; ++b) {
    if (!buttons_down_[b]) continue;
    InputEvent release;
    release.type = InputEvent::Type::release;
    release.button = static_cast<MouseButton>(b);
    for (auto it = script_.events.rbegin(); it != script_.events.rend(); ++it)
      if (it->kind == ScriptEvent::Kind::input &&
          (it->input.type == InputEvent::Type::move || it->input.type == InputEvent::Type::press)) {
        release.x = it->input.x;
        release.y = it->input.y;
        break;
      }
    release.time_s = t;
    script_.events.push_back(script_event(release));
  }
  ScriptEvent end;
  end.kind = ScriptEvent::Kind::frame;
  end.t_s = t;
  script_.events.push_back(end);
  recording_ = false;
  return std::move(script_);
}

}  // namespace qv
