#include "cli/window_options.h"

#include <cstdlib>
#include <optional>

#include "cli/arg_parse.h"
#include "cli/camera_angle_option.h"
#include "fileio/atomic_file.h"
#include "fileio/distinct_files.h"
#include "text/printable.h"

namespace qv {
namespace {

// The options: what parse_window_options accepts and what --help lists (--exit-after and
// --screenshot-on-exit are for tests and have no help line).
const ArgumentSpec& window_arguments() {
  static const ArgumentSpec spec{
      {{"--size", "", 1, "WxH", "window size in window units (default 1280x800)"},
       {"--record", "", 1, "FILE.jsonl",
        "record the session as an event script from the first event, written at exit\n"
        "(`quatview render MODEL --script FILE.jsonl` replays it; F9 then records nothing else)"},
       {"--state-out", "", 1, "STATE.json", "write the final state at exit, as `quatview render --state-out` does"},
       {"--content-scale", "", 1, "S", "text and panels at content scale 1 or 2 (default: the monitor's)"},
       {"--interactive-frames", "", 1, "on|off",
        "lighter frames while the model moves, the full picture 0.05 s after it rests (default on;\n"
        "off: every frame is the full picture)"},
       camera_angle_option_spec(),
       {"--exit-after", "", 1, "SECONDS", ""},
       {"--screenshot-on-exit", "", 1, "FILE.png", ""},
       {"--version", "", 0, "", "print the version and exit"},
       {"--help", "-h", 0, "", ""}},
      /*single_dash_options=*/true,
      /*last_wins=*/true};
  return spec;
}

}  // namespace

std::string window_usage() {
  return "usage: quatview [MODEL] [--size WxH] [--record EVENTS.jsonl] [--state-out STATE.json]\n"
         "\n"
         "Opens MODEL (.gltf or .glb; default: the bundled aircraft) in a window. Drag with the left button to\n"
         "rotate, right or middle button to pan, wheel to zoom; H lists every key. Drop a file to open it.\n"
         "Ctrl+Q or the window's close button quits.\n"
         "\n"
         "The panels' settings are kept in $XDG_CONFIG_HOME/quatview/imgui.ini (default ~/.config/quatview);\n"
         "F12 screenshots and F9 recordings go to the folder the Model panel shows (default: quatview/ in the\n"
         "pictures folder, ~/Pictures/quatview), each under a new name.\n"
         "\n" +
         options_help(window_arguments()) +
         "\n"
         "commands (quatview COMMAND --help for each):\n"
         "  render     draw a model headless into a PNG (no display needed)\n"
         "  rotation   convert, compose, apply and interpolate rotations\n"
         "  info       describe a glTF file\n"
         "  generate   write the bundled model or a test mesh as .glb\n"
         "  compare    compare a picture with a reference PNG (docs/testing-your-models.md)\n"
         "  trackball-lab  one pointer path through every trackball variant, measured (docs/trackball-lab.md)\n"
         "\n"
         "exit status: 0 success, 1 no display or no OpenGL, 2 bad arguments or input (an output that is the\n"
         "model, the settings file or another output), 3 an output could not be written (--record, --state-out\n"
         "and the exit picture are written together or not at all), 4 a comparison (compare, render --reference\n"
         "or --reference-trace) found a difference\n"
         "\n"
         "installed: bin/quatview, the bundled model, the desktop entry, the icon, this manual and the docs; for\n"
         "programs of your own the trackball and the rotation maths as libraries (the dev component, Debian's\n"
         "quatview-dev): headers in include/quatview/, libquatview-trackball and libquatview-rotation, the CMake\n"
         "package (find_package(quatview): quatview::trackball, quatview::rotation) and pkg-config files\n"
         "quatview-trackball and quatview-rotation (docs/library.md)\n";
}

std::string version_line() { return std::string("quatview ") + QUATVIEW_VERSION + "\n"; }

Expected<WindowCommand> parse_window_options(const std::vector<std::string>& args) {
  const Expected<ParsedArguments> parsed = parse_arguments(args, window_arguments());
  if (!parsed) return fail(parsed.error());
  const ParsedArguments& given = *parsed;
  WindowCommand command;
  if (given.has("--help")) {
    command.help = true;
    return command;
  }
  if (given.has("--version")) {
    command.version = true;
    return command;
  }
  WindowOptions& options = command.options;
  if (given.positional.size() > 1) return fail(ErrorKind::bad_input, "one MODEL only");
  if (!given.positional.empty()) options.model = given.positional[0];
  if (const std::string* v = given.value("--size")) {
    const std::optional<glm::ivec2> size = parse_size(*v);
    if (!size) return fail(ErrorKind::bad_input, "--size takes WxH, got " + quoted_printable(*v));
    options.size = *size;
  }
  if (const std::string* v = given.value("--exit-after")) {
    options.exit_after_s = std::atof(v->c_str());
    if (!(options.exit_after_s > 0.0)) return fail(ErrorKind::bad_input, "--exit-after takes seconds > 0");
  }
  options.record_path = given.value_or("--record", "");
  options.state_out_path = given.value_or("--state-out", "");
  options.screenshot_on_exit = given.value_or("--screenshot-on-exit", "");
  if (const std::string* v = given.value("--content-scale")) {
    if (*v != "1" && *v != "2")
      return fail(ErrorKind::bad_input, "--content-scale takes 1 or 2, got " + quoted_printable(*v));
    options.content_scale = *v == "2" ? 2.0f : 1.0f;
  }
  if (const std::string* v = given.value("--interactive-frames")) {
    if (*v != "on" && *v != "off")
      return fail(ErrorKind::bad_input, "--interactive-frames takes on or off, got " + quoted_printable(*v));
    options.interactive_frames = *v == "on";
  }
  const Expected<CameraAngle> angle = camera_angle_option(given);
  if (!angle) return fail(angle.error());
  options.camera_angle = *angle;
  return command;
}

Expected<void> check_window_outputs(const WindowOptions& options, const std::string& model,
                                    const std::string& settings_path) {
  std::vector<NamedFile> outputs;
  if (!settings_path.empty()) outputs.push_back({"the settings file", settings_path});
  if (!options.record_path.empty()) outputs.push_back({"--record", options.record_path});
  if (!options.state_out_path.empty()) outputs.push_back({"--state-out", options.state_out_path});
  if (!options.screenshot_on_exit.empty()) outputs.push_back({"--screenshot-on-exit", options.screenshot_on_exit});
  if (Expected<void> distinct = check_distinct_files({{"the model", model}}, outputs); !distinct) return distinct;
  // The settings file is checked when it is read and written (a refusal there costs the settings only).
  for (const NamedFile& output : outputs)
    if (output.path != settings_path)
      if (Expected<std::string> target = check_output_path(output.path); !target)
        return fail_with_prefix(output.role + ": ", target.error());
  return {};
}

}  // namespace qv
