#include "cli/trackball_lab_command.h"

#include <cmath>
#include <filesystem>

#include "cli/arg_parse.h"
#include "cli/asset_paths.h"
#include "cli/trackball_lab_path.h"
#include "cli/trackball_lab_pictures.h"
#include "fileio/distinct_files.h"
#include "report/lab_report.h"
#include "text/printable.h"

namespace qv {
namespace {

constexpr float kDefaultSize = 0.4f;
constexpr float kDefaultRadius = 0.8f;
constexpr int kDefaultPicturePx = 256;

const ArgumentSpec& lab_arguments() {
  static const ArgumentSpec spec{
      {{"--script", "", 1, "FILE", "replay the first left-button drag of this event script instead of a named path"},
       {"--size", "", 1, "S", "the named path's size: length, circle radius, spiral's end (default 0.4)"},
       {"--radius", "", 1, "R", "the ball's radius (default 0.8); both in halves of the window's shorter side"},
       {"--json", "", 0, "", "print the table as one JSON object"},
       {"--out", "", 1, "DIR",
        "write VARIANT.png (heat map | model after the path) per variant and overview.png\n"
        "into this existing folder, atomically; nothing else is written"},
       {"--model", "", 1, "FILE", "the model of the pictures (default: the bundled aircraft)"},
       {"--picture-size", "", 1, "N", "each picture's side in pixels, 16 to 1024 (default 256)"},
       {"--help", "-h", 0, "", "this text"}},
      /*single_dash_options=*/true,
      /*last_wins=*/true};
  return spec;
}

std::string usage() {
  return "usage: quatview trackball-lab PATH [--size S] [--radius R] [--json] [--out DIR]\n"
         "       quatview trackball-lab --script FILE [--radius R] [--json] [--out DIR]\n"
         "\n"
         "Replays one pointer path through every trackball variant (sphere, Bell's sheet and arcball x single\n"
         "and doubled angle x absolute and incremental, and the turntable) and prints, per variant:\n"
         "  closed_loop_deg  the net rotation of a path that ends where it started (0: path independent)\n"
         "  rim_jump_deg     the largest rotation between consecutive events (continuity at the rim)\n"
         "  homogeneity      max / min angle per pixel of 1-pixel drags over the disk (1: homogeneous)\n"
         "  roll_deg         the closed path's net rotation about the view axis\n"
         "  follow_deg       the grabbed ball point at the release vs the point under the cursor\n"
         "PATH is one of " +
         std::string(named_path_choices()) +
         ", centred on the ball, events 1 pixel apart, in an 800x800\n"
         "window; rim-crossing runs from the centre to the radius plus S.\n"
         "\n"
         "options:\n" +
         options_help(lab_arguments()) +
         "\n"
         "exit status: 0 success, 1 no OpenGL for the --out pictures, 2 bad arguments or input (not an event\n"
         "script, an unknown path, a size or radius not in (0, 10]), 3 --out is not a folder or cannot be written\n";
}

int bad_input(std::ostream& err, const std::string& message) {
  err << "quatview trackball-lab: " << printable(message, 1024) << "\n";
  return 2;
}

bool parse_fraction(const std::string* text, float fallback, float* out) {
  if (!text) {
    *out = fallback;
    return true;
  }
  char* end = nullptr;
  const float v = std::strtof(text->c_str(), &end);
  *out = v;
  return !text->empty() && *end == '\0' && std::isfinite(v) && v > 0.0f && v <= 10.0f;
}

}  // namespace

int run_trackball_lab_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const Expected<ParsedArguments> parsed = parse_arguments(args, lab_arguments());
  if (!parsed) return bad_input(err, parsed.error().message + " (see quatview trackball-lab --help)");
  const ParsedArguments& given = *parsed;
  if (given.has("--help")) {
    out << usage();
    return 0;
  }
  const std::string* script = given.value("--script");
  if (given.positional.size() > 1 || (script && !given.positional.empty()) || (!script && given.positional.empty()))
    return bad_input(err, "takes one PATH (" + std::string(named_path_choices()) +
                              ") or --script FILE (see quatview trackball-lab --help)");
  float size = 0.0f, radius = 0.0f;
  if (!parse_fraction(given.value("--size"), kDefaultSize, &size))
    return bad_input(err, "--size must be a number in (0, 10], got " + quoted_printable(*given.value("--size")));
  if (!parse_fraction(given.value("--radius"), kDefaultRadius, &radius))
    return bad_input(err, "--radius must be a number in (0, 10], got " + quoted_printable(*given.value("--radius")));
  if (radius < 0.05f) return bad_input(err, "--radius must be at least 0.05 (the trackball's smallest ball)");
  int picture_px = kDefaultPicturePx;
  if (const std::string* v = given.value("--picture-size")) {
    char* end = nullptr;
    const long n = std::strtol(v->c_str(), &end, 10);
    if (v->empty() || *end != '\0' || n < 16 || n > 1024)
      return bad_input(err, "--picture-size must be a whole number from 16 to 1024, got " + quoted_printable(*v));
    picture_px = int(n);
  }
  const std::string model = given.value_or("--model", bundled_model_path());
  const std::string out_dir = given.value_or("--out", "");

  Expected<PointerPath> path = fail(ErrorKind::bad_input, "");
  if (script) {
    path = pointer_path_from_script(*script);
  } else {
    const std::optional<NamedPath> named = parse_named_path(given.positional.front());
    if (!named)
      return bad_input(err, "unknown path " + quoted_printable(given.positional.front()) + " (one of " +
                                named_path_choices() + ", or --script FILE)");
    path = make_named_path(*named, size, radius);
  }
  if (!path) return bad_input(err, path.error().message);

  if (!out_dir.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_directory(out_dir, ec)) {
      err << "quatview trackball-lab: --out " << quoted_printable(out_dir) << " is not an existing folder\n";
      return 3;
    }
    std::vector<NamedFile> outputs;
    for (const LabVariant& v : lab_variants(radius)) outputs.push_back({"--out", out_dir + "/" + lab_picture_file(v)});
    outputs.push_back({"--out", out_dir + "/overview.png"});
    std::vector<NamedFile> inputs{{"--model", model}};
    if (script) inputs.push_back({"--script", *script});
    if (Expected<void> distinct = check_distinct_files(inputs, outputs); !distinct)
      return bad_input(err, distinct.error().message);
  }

  const LabResult result = run_trackball_lab(*path, radius);
  if (given.has("--json")) {
    JsonWriter json;
    write_lab_json(json, result);
    out << json.str() << "\n";
  } else {
    write_lab_table(out, result);
  }
  if (out_dir.empty()) return 0;
  const Expected<std::vector<std::string>> written = write_lab_pictures(result, out_dir, model, picture_px);
  if (!written) {
    err << "quatview trackball-lab: " << printable(written.error().message, 1024) << "\n";
    return exit_code_of(written.error().kind);
  }
  if (!given.has("--json")) {
    char scale[96];
    std::snprintf(scale, sizeof scale, "heat maps: 0 (dark blue) to %.3f deg/px (yellow)\n",
                  heat_map_top_deg_per_px(result));
    out << scale;
    for (const std::string& f : *written) out << f << "\n";
  }
  return 0;
}

}  // namespace qv
