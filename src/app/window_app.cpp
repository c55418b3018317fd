#include "app/window_app.h"

#include <unistd.h>

#include <ctime>
#include <filesystem>

#include "app/arg_parse.h"
#include "app/viewer_panels.h"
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

std::string timestamped_name(const char* prefix) {
  std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&now));
  return std::string(prefix) + buf + ".png";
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

bool run_window_frame(GlfwWindow& window, ImGuiLayer& ui, Viewer& viewer, const WindowOptions& options) {
  // Idle: sleep in the event wait until input arrives (no redraw, no CPU); animating: poll, vsync paces.
  const auto& events = window.wait_events(viewer.needs_redraw() ? 0.0 : 0.25);
  for (const InputEvent& e : events) viewer.handle(e, ui.wants_mouse(), ui.wants_keyboard());
  if (!events.empty()) viewer.mark_dirty();

  double now = window.time_s();
  bool quit_now = window.should_close() || (options.exit_after_s > 0.0 && now >= options.exit_after_s);
  if (!viewer.needs_redraw() && !quit_now) return true;

  glm::ivec2 window_size = window.window_size(), fb_size = window.framebuffer_size();
  static double last_s = now;
  float dt = static_cast<float>(now - last_s);
  last_s = now;
  viewer.frame(now, window_size, fb_size);
  HostRequests requests = viewer.take_requests();
  if (requests.screenshot && !requests.screenshot_with_panels)
    save_framebuffer(fb_size, timestamped_name("quatview-"), viewer);
  if (viewer.settings().show_panels || viewer.settings().show_help) {
    glm::vec2 scale = window_size.x > 0 ? glm::vec2(fb_size) / glm::vec2(window_size) : glm::vec2(1.0f);
    ui.begin_frame(window_size, scale, dt);
    draw_viewer_panels(viewer, dt);
    ui.end_frame_and_draw();
  }
  if (requests.screenshot && requests.screenshot_with_panels)
    save_framebuffer(fb_size, timestamped_name("quatview-"), viewer);
  if (quit_now && !options.screenshot_on_exit.empty()) save_framebuffer(fb_size, options.screenshot_on_exit, viewer);
  window.swap_buffers();
  // ImGui settles hover and layout over a couple of frames after input.
  if (!events.empty()) viewer.mark_dirty();
  if (requests.quit) window.request_close();
  return !quit_now;
}

}  // namespace qv
