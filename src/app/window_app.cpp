#include "app/window_app.h"

#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "app/arg_parse.h"
#include "app/viewer_panels.h"
#include "ui/panel_settings_ini.h"
#include "image/png_io.h"
#include "render/read_pixels.h"

namespace qv {
namespace {

const char* kUsage =
    "usage: quatview [MODEL] [--size WxH]\n"
    "\n"
    "Opens MODEL (.gltf or .glb; default: the bundled aircraft) in a window. Drag with the left button to\n"
    "rotate, right or middle button to pan, wheel to zoom; H lists every key. Drop a file to open it.\n"
    "\n"
    "commands (quatview COMMAND --help for each):\n"
    "  render     draw a model headless into a PNG (no display needed)\n"
    "  rotation   convert, compose, apply and interpolate rotations\n"
    "  info       describe a glTF file\n"
    "  generate   write the bundled model or a test mesh as .glb\n";

std::string timestamped_name(const char* prefix, const char* extension = ".png") {
  std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&now));
  return std::string(prefix) + buf + extension;
}

// The script key for a viewer key, when the key is one of the trackball actions a script can replay.
std::optional<ScriptKey> script_key_for(const InputEvent& e) {
  const KeyBinding* b = find_binding(e.key, e.mods);
  if (!b) return std::nullopt;
  switch (b->action) {
    case ViewerAction::quit_or_cancel: return ScriptKey::escape;
    case ViewerAction::undo: return ScriptKey::undo;
    case ViewerAction::redo: return ScriptKey::redo;
    case ViewerAction::reset: return ScriptKey::reset;
    case ViewerAction::snap_canonical: return ScriptKey::snap;
    default: return std::nullopt;
  }
}

void toggle_recording(ScriptRecorder& recorder, Viewer& viewer, glm::ivec2 window_size, double now) {
  if (!recorder.recording()) {
    recorder.start(window_size, viewer.trackball().settings(), now);
    viewer.set_status("recording the trackball (F9 stops)");
    return;
  }
  EventScript script = recorder.stop(now);
  std::string path = timestamped_name("quatview-", ".jsonl");
  std::ofstream file(path, std::ios::binary);
  file << format_event_script(script);
  file.close();
  viewer.set_status(file ? "recorded " + std::to_string(script.events.size()) + " events to " + path
                         : "could not write " + path);
}

void save_framebuffer(glm::ivec2 size, const std::string& path, Viewer& viewer) {
  Image image;
  image.width = size.x;
  image.height = size.y;
  read_framebuffer_rgba(size.x, size.y, image.rgba);
  std::string error;
  if (image.rgba.empty())
    viewer.set_status("screenshot skipped: the window has no pixels (minimised?)");
  else if (write_png(path, image, &error))
    viewer.set_status("saved " + path);
  else
    viewer.set_status(error);
}

}  // namespace

// --- ScriptRecorder ---

double ScriptRecorder::since_start(double t_s) const {
  // Host clocks are monotonic, but a script must never go back even by rounding.
  double t = std::max(0.0, t_s - start_s_);
  return script_.events.empty() ? t : std::max(t, script_.events.back().t_s);
}

void ScriptRecorder::start(glm::ivec2 window_size, const TrackballSettings& settings, double t_s) {
  recording_ = true;
  pressed_ = false;
  start_s_ = t_s;
  script_ = {};
  ScriptEvent size;
  size.type = ScriptEventType::size;
  size.size = glm::max(window_size, glm::ivec2(1));
  script_.events.push_back(size);
  record_settings(settings, t_s);
}

void ScriptRecorder::record_settings(const TrackballSettings& settings, double t_s) {
  if (!recording_) return;
  ScriptEvent set;
  set.type = ScriptEventType::set;
  set.t_s = since_start(t_s);
  set.settings = change_all(settings);
  ScriptEvent probe = set;
  probe.t_s = 0.0;
  std::string text = format_script_event(probe);  // the settings alone, to compare
  if (text == last_settings_) return;
  last_settings_ = text;
  script_.events.push_back(set);
}

void ScriptRecorder::record(const InputEvent& e, bool ui_captured) {
  if (!recording_) return;
  ScriptEvent out;
  out.t_s = since_start(e.time_s);
  out.position_px = glm::vec2(static_cast<float>(e.x), static_cast<float>(e.y));
  switch (e.type) {
    case InputEvent::Type::press:
      if (ui_captured || e.button != MouseButton::left || pressed_) return;
      out.type = ScriptEventType::press;
      out.mods = e.mods;
      pressed_ = true;
      break;
    case InputEvent::Type::move:
      if (!pressed_) return;  // hovers do nothing in a replay
      out.type = ScriptEventType::move;
      break;
    case InputEvent::Type::release:
      if (e.button != MouseButton::left || !pressed_) return;
      out.type = ScriptEventType::release;
      pressed_ = false;
      break;
    case InputEvent::Type::key: {
      if (ui_captured) return;
      std::optional<ScriptKey> key = script_key_for(e);
      if (!key) return;
      out.type = ScriptEventType::key;
      out.key = *key;
      break;
    }
    case InputEvent::Type::resize: {
      out.type = ScriptEventType::size;
      out.size = glm::max(glm::ivec2(e.width, e.height), glm::ivec2(1));
      break;
    }
    default: return;
  }
  script_.events.push_back(out);
}

EventScript ScriptRecorder::stop(double t_s) {
  if (pressed_) {  // a script must pair its presses; end the drag where the pointer last was
    ScriptEvent release;
    release.type = ScriptEventType::release;
    release.t_s = since_start(t_s);
    for (auto it = script_.events.rbegin(); it != script_.events.rend(); ++it)
      if (it->type == ScriptEventType::move || it->type == ScriptEventType::press) {
        release.position_px = it->position_px;
        break;
      }
    script_.events.push_back(release);
  }
  ScriptEvent end;
  end.type = ScriptEventType::frame;
  end.t_s = since_start(t_s);
  script_.events.push_back(end);
  recording_ = false;
  pressed_ = false;
  last_settings_.clear();
  return std::move(script_);
}

int parse_window_options(const std::vector<std::string>& args, WindowOptions* options, std::ostream& out,
                         std::ostream& err) {
  ArgCursor cursor(args);
  std::string error;
  auto fail = [&](const std::string& message) {
    err << "quatview: " << message << "\n(see quatview --help)\n";
    return 2;
  };
  while (!cursor.done()) {
    const std::string& arg = cursor.next();
    if (arg == "-h" || arg == "--help") {
      out << kUsage;
      return 0;
    } else if (arg == "--size") {
      auto v = cursor.value_of(arg, &error);
      if (!v) return fail(error);
      auto size = parse_size(*v);
      if (!size) return fail("--size takes WxH, got '" + *v + "'");
      options->size = *size;
    } else if (arg == "--exit-after") {
      auto v = cursor.value_of(arg, &error);
      if (!v) return fail(error);
      options->exit_after_s = std::atof(v->c_str());
      if (!(options->exit_after_s > 0.0)) return fail("--exit-after takes seconds > 0");
    } else if (arg == "--screenshot-on-exit") {
      auto v = cursor.value_of(arg, &error);
      if (!v) return fail(error);
      options->screenshot_on_exit = *v;
    } else if (!arg.empty() && arg[0] == '-') {
      return fail("unknown option '" + arg + "'");
    } else if (options->model.empty()) {
      options->model = arg;
    } else {
      return fail("one MODEL only");
    }
  }
  return -1;
}

std::string bundled_model_path() {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path candidates[] = {exe.parent_path() / "assets/quatview_plane.glb",
                                 exe.parent_path().parent_path() / "assets/quatview_plane.glb",
                                 fs::path(QUATVIEW_SOURCE_DIR) / "assets/quatview_plane.glb"};
  for (const fs::path& p : candidates)
    if (fs::is_regular_file(p, ec)) return p.string();
  return (fs::path(QUATVIEW_SOURCE_DIR) / "assets/quatview_plane.glb").string();
}

bool run_window_frame(GlfwWindow& window, ImGuiLayer& ui, Viewer& viewer, WindowSession& session,
                      const WindowOptions& options) {
  ScriptRecorder& recorder = session.recorder;
  // Idle: sleep in the event wait until input arrives (no redraw, no CPU); animating: poll, vsync paces.
  const auto& events = window.wait_events(viewer.needs_redraw() ? 0.0 : 0.25);
  for (const InputEvent& e : events) {
    bool captured = e.type == InputEvent::Type::key ? ui.wants_keyboard() : ui.wants_mouse();
    recorder.record(e, captured);
    viewer.handle(e, ui.wants_mouse(), ui.wants_keyboard());
  }
  if (!events.empty()) viewer.mark_dirty();

  double now = window.time_s();
  recorder.record_settings(viewer.trackball().settings(), now);
  bool quit_now = window.should_close() || (options.exit_after_s > 0.0 && now >= options.exit_after_s);
  if (!viewer.needs_redraw() && !quit_now) return true;

  glm::ivec2 window_size = window.window_size(), fb_size = window.framebuffer_size();
  // Animation time: since the last drawn frame, capped so that the first frame after an idle wait does
  // not jump (closed-form spins use absolute time and are unaffected).
  float dt = session.last_frame_s < 0.0 ? 0.0f : static_cast<float>(std::min(now - session.last_frame_s, 0.1));
  session.last_frame_s = now;
  viewer.frame(now, window_size, fb_size);
  HostRequests requests = viewer.take_requests();
  if (requests.toggle_recording) toggle_recording(recorder, viewer, window_size, now);
  if (requests.screenshot && !requests.screenshot_with_panels)
    save_framebuffer(fb_size, timestamped_name("quatview-"), viewer);
  {
    // Always one ImGui frame, even with the panels hidden: draw_viewer_panels then clears what the panels
    // put in the scene, and ImGui keeps its input state current.
    glm::vec2 scale = window_size.x > 0 ? glm::vec2(fb_size) / glm::vec2(window_size) : glm::vec2(1.0f);
    ui.begin_frame(window_size, scale, dt);
    draw_viewer_panels(viewer, dt);
    ui.end_frame_and_draw();
  }
  if (requests.screenshot && requests.screenshot_with_panels)
    save_framebuffer(fb_size, timestamped_name("quatview-"), viewer);
  if (quit_now && !options.screenshot_on_exit.empty()) save_framebuffer(fb_size, options.screenshot_on_exit, viewer);
  window.swap_buffers();
  // The readout: this frame's work, from input to the swap (shown next frame; idle waits excluded).
  viewer.set_frame_ms(static_cast<float>((window.time_s() - now) * 1000.0));
  // ImGui settles hover and layout over a couple of frames after input.
  if (!events.empty()) viewer.mark_dirty();
  if (requests.quit) window.request_close();
  return !quit_now;
}

}  // namespace qv
