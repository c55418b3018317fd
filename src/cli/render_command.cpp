#include "cli/render_command.h"

#include <optional>

#include "cli/arg_parse.h"
#include "cli/camera_angle_option.h"
#include "cli/render_reference.h"
#include "cli/render_sequence.h"
#include "fileio/atomic_file.h"
#include "fileio/atomic_file_set.h"
#include "fileio/distinct_files.h"
#include "hosts/headless_render.h"
#include "image/png_io.h"
#include "image/render_size.h"
#include "math/rotation_spec.h"
#include "platform/huge_page_restart.h"
#include "text/printable.h"
#include "viewer/viewer.h"

namespace qv {
namespace {

// The options of a render as a test of a model (render_reference.h) and of picture sequences
// (render_sequence.h), before --help.
ArgumentSpec with_test_options(ArgumentSpec spec) {
  for (const std::vector<OptionSpec>* more : {&render_reference_options(), &render_sequence_options()})
    spec.options.insert(spec.options.end() - 1, more->begin(), more->end());
  return spec;
}

// The options: what parse_arguments accepts and what --help lists.
const ArgumentSpec& render_arguments() {
  static const ArgumentSpec spec = with_test_options(
      {{{"--output", "-o", 1, "FILE.png",
         "where to write the picture (required unless --reference, --reference-trace or\n"
         "--trace is given; a pattern with --every and --turntable)"},
        {"--size", "", 1, "WxH", "picture size in pixels (default 800x600)"},
        {"--orientation", "", 1, "SPEC",
         "model orientation, any `quatview rotation` SPEC, e.g. quat:w,x,y,z,\n"
         "axis:x,y,z:DEG, euler:ZXY:30,20,10 (default: identity, the front forward)"},
        {"--zoom", "", 1, "F", "camera zoom factor (default 1; the model's bounding sphere fills the view)"},
        {"--overlay", "", 0, "", "draw the trackball overlay (ball silhouette, Bell's seam, drag arc)"},
        {"--shading", "", 1, "pbr|flat",
         "pbr (default): metallic-roughness materials under a studio rig and\n"
         "environment; flat: base colour, one light (the teaching shading)"},
        {"--camera", "", 1, "N", "look through the model file's camera N (quatview info lists them)"},
        camera_angle_option_spec(),
        {"--frame", "", 1, "still|interactive",
         "still (default): the full picture; interactive: what the window draws while\n"
         "the model moves, at its coarsest (the smallest simplified mesh; from 50,000\n"
         "triangles 0.35 of the resolution stretched)"},
        {"--ui", "", 0, "", "draw the panels too"},
        {"--panels", "", 1, "FILE.ini", "with --ui: start from this imgui.ini (open panels, panel choices); read only"},
        {"--content-scale", "", 1, "S", "with --ui: HiDPI content scale 1 or 2 (fonts and panels scale; default 1)"},
        {"--script", "", 1, "FILE.jsonl", "replay an event script (see docs/event-script.md) before drawing"},
        {"--state-out", "", 1, "FILE.json", "write the trackball's final state (orientation in every representation)"},
        {"--help", "-h", 0, "", "this text"}},
       /*single_dash_options=*/true,
       /*last_wins=*/true});
  return spec;
}

std::string usage() {
  return "usage: quatview render MODEL -o OUT.png [options]\n"
         "       quatview render MODEL --script S.jsonl --reference REF.png --reference-trace REF.jsonl [options]\n"
         "       quatview render MODEL --script S.jsonl --every MS -o 'out_{frame:04}.png' [options]\n"
         "       quatview render MODEL --turntable N -o 'out_{frame:04}.png' [options]\n"
         "\n"
         "Draws MODEL (.gltf or .glb) headless (Mesa OSMesa, no display needed) and writes an RGBA PNG.\n"
         "\n"
         "options:\n" +
         options_help(render_arguments()) +
         "\n"
         "The picture is at most 16384 pixels per side and 2^26 pixels in all (also for a script's size line).\n"
         "A script's double-clicks (each draws a frame) and its pictures draw at most 2^28 pixels in all.\n"
         "Outputs are written atomically, all or none, and must not be the model, the script, the panels file,\n"
         "a reference or each other.\n"
         "\n" +
         render_reference_help() + "\n" + render_sequence_help() +
         "\n"
         "exit status: 0 written (with a reference: every comparison matches), 1 no OpenGL (OSMesa missing),\n"
         "2 bad arguments or input (a model that fails to load, a malformed script, a script past its budget,\n"
         "out of memory for the picture, a reference that is missing, not a PNG or of another size, a\n"
         "malformed trace, too many pictures), 3 an output (a PNG, a trace, STATE.json or standard output)\n"
         "could not be written, 4 a comparison found a difference\n";
}

struct RenderArgs {
  std::string model;
  std::string output;
  glm::ivec2 size{800, 600};
  bool size_given = false;
  std::optional<glm::dquat> orientation;
  float zoom = 1.0f;
  bool overlay = false;
  bool ui = false;
  bool flat_shading = false;
  bool interactive_frame = false;
  int file_camera = -1;
  CameraAngle camera_angle = CameraAngle::three_quarter;
  std::string script;
  std::string state_out;
  std::string panels;
  float content_scale = 1.0f;
};

int usage_error(std::ostream& err, const std::string& message) {
  err << "quatview render: " << printable(message, 1024) << "\n(see quatview render --help)\n";
  return 2;
}

// Exit 3: the output could not be written.
int output_error(std::ostream& err, const std::string& message) {
  err << "quatview render: " << printable(message, 1024) << "\n";
  return 3;
}

}  // namespace

int run_render_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const Expected<ParsedArguments> parsed = parse_arguments(args, render_arguments());
  if (!parsed) return usage_error(err, parsed.error().message);
  const ParsedArguments& given = *parsed;
  if (given.has("--help")) {
    out << usage();
    return 0;
  }
  RenderArgs a;
  if (given.positional.size() > 1) {
    return usage_error(err, "one MODEL only (got " + quoted_printable(given.positional[0]) + " and " +
                                quoted_printable(given.positional[1]) + ")");
  }
  if (!given.positional.empty()) a.model = given.positional[0];
  a.output = given.value_or("--output", "");
  if (const std::string* v = given.value("--size")) {
    const std::optional<glm::ivec2> size = parse_size(*v);
    if (!size) {
      return usage_error(err, "--size takes WxH, at most " + std::to_string(kMaxRenderSide) + " per side and " +
                                  std::to_string(kMaxRenderPixels) + " pixels (2^26), got " + quoted_printable(*v));
    }
    a.size = *size;
    a.size_given = true;
  }
  if (const std::string* v = given.value("--orientation")) {
    const Expected<ParsedRotation> spec = parse_rotation_spec(*v);
    if (!spec) return usage_error(err, "--orientation: " + spec.error().message);
    a.orientation = spec->rotation;
  }
  if (const std::string* v = given.value("--zoom")) {
    char* end = nullptr;
    const double zoom = std::strtod(v->c_str(), &end);
    if (end == v->c_str() || *end != '\0' || !(zoom > 0.0) || zoom > 50.0)
      return usage_error(err, "--zoom takes a number in (0, 50], got " + quoted_printable(*v));
    a.zoom = static_cast<float>(zoom);
  }
  a.overlay = given.has("--overlay");
  if (const std::string* v = given.value("--shading")) {
    if (*v != "pbr" && *v != "flat")
      return usage_error(err, "--shading takes pbr or flat, got " + quoted_printable(*v));
    a.flat_shading = *v == "flat";
  }
  if (const std::string* v = given.value("--frame")) {
    if (*v != "still" && *v != "interactive")
      return usage_error(err, "--frame takes still or interactive, got " + quoted_printable(*v));
    a.interactive_frame = *v == "interactive";
  }
  if (const std::string* v = given.value("--camera")) {
    char* end = nullptr;
    const long index = std::strtol(v->c_str(), &end, 10);
    if (end == v->c_str() || *end != '\0' || index < 0 || index > 1000000)
      return usage_error(err, "--camera takes a camera index, got " + quoted_printable(*v));
    a.file_camera = int(index);
  }
  const Expected<CameraAngle> angle = camera_angle_option(given);
  if (!angle) return usage_error(err, angle.error().message);
  a.camera_angle = *angle;
  a.ui = given.has("--ui");
  a.panels = given.value_or("--panels", "");
  a.script = given.value_or("--script", "");
  a.state_out = given.value_or("--state-out", "");
  if (const std::string* v = given.value("--content-scale")) {
    if (*v != "1" && *v != "2") return usage_error(err, "--content-scale takes 1 or 2, got " + quoted_printable(*v));
    a.content_scale = *v == "2" ? 2.0f : 1.0f;
  }
  if (a.model.empty()) return usage_error(err, "missing MODEL");
  const Expected<RenderReference> reference = parse_render_reference(given, !a.script.empty());
  if (!reference) return usage_error(err, reference.error().message);
  const Expected<std::optional<RenderSequence>> sequence = parse_render_sequence(given, a.output, !a.script.empty());
  if (!sequence) return usage_error(err, sequence.error().message);
  if (*sequence && (reference->compares() || reference->needs_trace()))
    return usage_error(err, "a sequence (--every, --turntable) takes no --reference, --reference-trace or --trace");
  if (a.output.empty() && !reference->compares() && reference->trace.empty())
    return usage_error(err, "missing -o OUT.png");
  if (!a.panels.empty() && !a.ui) return usage_error(err, "--panels needs --ui");
  if (*sequence && (*sequence)->every_ms > 0.0 && a.ui)
    return usage_error(err, "--every draws without the panels (they would move the 3D viewport mid-replay)");

  // Before anything is read: no output may be an input or another output (`render M -o M` would turn the
  // model into a PNG), and each output must be a regular file or a new one in an existing folder.
  std::vector<NamedFile> inputs{{"the model", a.model}};
  if (!a.script.empty()) inputs.push_back({"--script", a.script});
  if (!a.panels.empty()) inputs.push_back({"--panels", a.panels});
  std::vector<NamedFile> outputs;
  if (!a.output.empty() && !*sequence) outputs.push_back({"-o", a.output});
  if (!a.state_out.empty()) outputs.push_back({"--state-out", a.state_out});
  add_reference_files(*reference, inputs, outputs);
  if (Expected<void> distinct = check_distinct_files(inputs, outputs); !distinct)
    return usage_error(err, distinct.error().message);
  for (const NamedFile& output : outputs)
    if (Expected<std::string> target = check_output_path(output.path); !target)
      return output_error(err, output.role + ": " + target.error().message);
  std::vector<std::string> sequence_files;
  if (*sequence) {
    Expected<std::vector<std::string>> paths = sequence_paths(**sequence, a.script, inputs, outputs);
    if (!paths) {
      err << "quatview render: " << printable(paths.error().message, 1024) << "\n";
      return exit_code_of(paths.error().kind);
    }
    sequence_files = std::move(*paths);
  }

  // Arguments are valid and a render is about to allocate: restart once with huge pages (see the header).
  std::vector<std::string> command_args{"render"};
  command_args.insert(command_args.end(), args.begin(), args.end());
  restart_with_huge_pages(command_args);

  HeadlessOptions options;
  options.size = a.size;
  options.size_given = a.size_given;
  options.orientation = a.orientation;
  options.zoom = a.zoom;
  options.overlay = a.overlay;
  options.flat_shading = a.flat_shading;
  options.interactive_frame = a.interactive_frame;
  options.file_camera = a.file_camera;
  options.camera_angle = a.camera_angle;
  options.ui = a.ui;
  options.script_path = a.script;
  options.state = !a.state_out.empty();
  options.panels_ini_path = a.panels;
  options.content_scale = a.content_scale;
  options.trace = reference->needs_trace();
  if (*sequence) return run_render_sequence(**sequence, sequence_files, a.model, a.state_out, options, out, err);
  const Expected<LoadedReferences> references = load_references(*reference);
  if (!references) {
    err << "quatview render: " << printable(references.error().message, 1024) << "\n";
    return exit_code_of(references.error().kind);
  }
  const Expected<HeadlessPicture> picture = render_headless(a.model, options);
  if (!picture) {
    err << "quatview render: " << printable(picture.error().message, 1024) << "\n";
    return exit_code_of(picture.error().kind);
  }
  for (const std::string& warning : picture->warnings)
    err << "quatview render: warning: " << printable(warning, 1024) << "\n";
  if (reference->compares() || !reference->trace.empty())
    return finish_render_reference(*reference, *references, a.output, a.state_out, *picture, out, err);
  // The PNG and STATE.json are placed together or not at all (fileio/atomic_file_set.h).
  const Expected<std::string> png = png_bytes(picture->image);
  if (!png) return output_error(err, "cannot write PNG " + quoted_printable(a.output) + ": " + png.error().message);
  AtomicFileSet files;
  Expected<void> written = files.add(a.output, *png, "PNG");
  if (written && !a.state_out.empty()) written = files.add(a.state_out, picture->state_json, "STATE.json");
  if (written) written = files.commit();
  if (!written) return output_error(err, written.error().message);
  out << printable(a.output, kPrintablePathBytes) << "\n";
  return 0;
}

}  // namespace qv
