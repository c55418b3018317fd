// quatview: an OpenGL virtual-trackball viewer for glTF models, and its headless commands.
// The window's recipe, in the order of Dear ImGui's example main: poll, handle, panels, frame, swap.
// Everything it calls is reachable from tests (Viewer, WindowSession); an event script replays the same
// Viewer::handle and Viewer::frame.
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "cli/asset_paths.h"
#include "cli/cli.h"
#include "cli/standard_streams.h"
#include "cli/window_options.h"
#include "fileio/atomic_file.h"
#include "fileio/regular_file.h"
#include "hosts/imgui_layer.h"
#include "hosts/settings_file.h"
#include "hosts/window_session.h"
#include "platform/glfw_window.h"
#include "text/printable.h"
#include "viewer/viewer.h"

namespace {

int run_window(int argc, char** argv) {
  const qv::Expected<qv::WindowCommand> command = qv::parse_window_options({argv + 1, argv + argc});
  if (!command) {
    std::cerr << "quatview: " << qv::printable(command.error().message, 1024) << "\n(see quatview --help)\n";
    return qv::finish_standard_output(2, "quatview");
  }
  if (command->help) {
    std::cout << qv::window_usage();
    return qv::finish_standard_output(0, "quatview");
  }
  if (command->version) {
    std::cout << qv::version_line();
    return qv::finish_standard_output(0, "quatview");
  }
  const qv::WindowOptions& options = command->options;
  std::string model = options.model.empty() ? qv::bundled_model_path() : options.model;
  if (!qv::names_regular_file(model)) {  // for the message only: the loader checks again on its descriptor
    if (options.model.empty())
      std::cerr << "quatview: the bundled model " << qv::quoted_printable(model)
                << " is missing (reinstall quatview, or give a MODEL)\n";
    else
      std::cerr << "quatview: " << qv::quoted_printable(model)
                << " is neither a command nor a model file (see quatview --help)\n";
    return 2;
  }
  qv::SettingsFile settings(qv::SettingsFile::default_path(qv::process_environment()));
  if (const qv::Expected<void> outputs = qv::check_window_outputs(options, model, settings.path()); !outputs) {
    std::cerr << "quatview: " << qv::printable(outputs.error().message, 1024) << "\n";
    return qv::exit_code_of(outputs.error().kind);
  }

  // 1. Window and GL context
  qv::Expected<std::unique_ptr<qv::GlfwWindow>> opened =
      qv::GlfwWindow::create(options.size.x, options.size.y, "quatview");
  if (!opened) {
    std::cerr << "quatview: " << qv::printable(opened.error().message, 1024)
              << "\nquatview: without a display, draw a picture with "
              << "`quatview render MODEL -o out.png`\n";
    return qv::exit_code_of(opened.error().kind);
  }
  std::unique_ptr<qv::GlfwWindow> window = std::move(*opened);

  // 2. ImGui
  qv::ImGuiLayer ui;
  const float ui_scale = options.content_scale > 0.0f ? options.content_scale : window->ui_scale();
  if (const qv::Expected<void> ready = ui.init(window.get(), ui_scale); !ready) {
    std::cerr << "quatview: " << qv::printable(ready.error().message, 1024) << "\n";
    return qv::exit_code_of(ready.error().kind);
  }

  // 3. Viewer
  qv::Viewer viewer;
  if (const qv::Expected<void> ready = viewer.init_gl(); !ready) {
    std::cerr << "quatview: " << qv::printable(ready.error().message, 1024) << "\n";
    return qv::exit_code_of(ready.error().kind);
  }
  viewer.settings().content_scale = ui_scale >= 1.5f ? 2.0f : 1.0f;
  // The settings (imgui.ini in the settings folder) are read before the first NewFrame, through the
  // panels' handler, so windows and panel choices start as they were left.
  ui.register_panel_settings(&viewer.panel_state(), &viewer.settings().axis_demo);
  settings.load(std::cerr);
  viewer.open_model(model);  // on a worker thread: the window stays responsive while a big file loads

  // Main loop
  qv::WindowSession session(options, *window, ui, viewer);
  while (session.running()) {
    session.poll_begins();
    for (const qv::InputEvent& event : window->wait_events(session.wait_timeout_s())) session.handle(event);
    session.poll_returned();
    if (!session.needs_frame()) {
      session.draw_still_pieces();  // one piece of a still frame in progress, then the next poll
      continue;
    }
    session.run_panels();
    session.draw_view();          // the 3D view at the time needs_frame() advanced to
    session.after_view();         // a screenshot without the panels is taken here
    ui.draw(viewer.repainted());  // the panels over what the frame repainted
    session.after_frame();
    window->swap_buffers();
    session.end_frame();
    settings.save_if_wanted(std::cerr);
  }
  int exit_code = session.finish(std::cerr);

  // Cleanup (reverse order), except that ImGui goes first, once the settings are saved from it and the
  // viewer's panel state. The viewer's GL objects then die with it, before the window's context.
  settings.save(std::cerr);
  ui.shutdown();
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  qv::guard_standard_streams();
  qv::install_write_signal_handling();  // a closed pipe or `ulimit -f` is a failed write (exit 3), not a death
  if (qv::is_subcommand(argc, argv)) return qv::run_cli(argc, argv);
  try {
    return run_window(argc, argv);
  } catch (const std::bad_alloc&) {
    std::cerr << "quatview: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "quatview: internal error: " << qv::printable(e.what(), 1024) << "\n";
  }
  return 2;
}
