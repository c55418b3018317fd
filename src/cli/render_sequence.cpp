#include "cli/render_sequence.h"

#include <cstdio>
#include <cstdlib>

#include "fileio/atomic_file.h"
#include "fileio/atomic_file_set.h"
#include "image/png_io.h"
#include "scripts/event_script.h"
#include "scripts/script_replay.h"
#include "text/printable.h"

namespace qv {
namespace {

constexpr const char* kPlaceholder = "{frame";

int report(std::ostream& err, const Error& error) {
  err << "quatview render: " << printable(error.message, 1024) << "\n";
  return exit_code_of(error.kind);
}

}  // namespace

const std::vector<OptionSpec>& render_sequence_options() {
  static const std::vector<OptionSpec> options{
      {"--every", "", 1, "MS",
       "with --script: a picture every MS milliseconds of script time, from 0 to the\n"
       "script's end; -o is then a pattern (below)"},
      {"--turntable", "", 1, "N", "N pictures of a full turn about the view's up axis; -o is a pattern"},
  };
  return options;
}

std::string render_sequence_help() {
  return "With --every or --turntable, -o is a pattern: {frame} becomes the picture's number from 0 and\n"
         "{frame:04} the number padded with zeros to 4 digits (any width 1 to 9): -o 'out_{frame:04}.png'\n"
         "writes out_0000.png, out_0001.png, ...; exactly one placeholder, at most " +
         std::to_string(kMaxSequencePictures) +
         " pictures. No name may be an\n"
         "input or another output. The pictures are written together: all of them, or none when the\n"
         "command fails.\n";
}

Expected<FramePattern> parse_frame_pattern(const std::string& pattern) {
  const auto bad = [&](const std::string& why) {
    return fail(ErrorKind::bad_input, "-o " + quoted_printable(pattern) + ": " + why +
                                          " (a sequence needs a pattern such as 'out_{frame:04}.png')");
  };
  const std::size_t at = pattern.find(kPlaceholder);
  if (at == std::string::npos) return bad("no {frame} in the pattern");
  const std::size_t close = pattern.find('}', at);
  if (close == std::string::npos) return bad("{frame is not closed");
  const std::string inside = pattern.substr(at + 6, close - at - 6);  // "" or ":0W"
  FramePattern p;
  if (!inside.empty()) {
    if (inside.size() != 3 || inside[0] != ':' || inside[1] != '0' || inside[2] < '1' || inside[2] > '9')
      return bad("the placeholder is {frame} or {frame:0W} with W from 1 to 9");
    p.width = inside[2] - '0';
  }
  p.before = pattern.substr(0, at);
  p.after = pattern.substr(close + 1);
  if ((p.before + p.after).find_first_of("{}") != std::string::npos) return bad("one {frame} and no other brace");
  return p;
}

std::string frame_path(const FramePattern& pattern, int frame) {
  char number[24];
  std::snprintf(number, sizeof number, "%0*d", pattern.width, frame);
  return pattern.before + number + pattern.after;
}

Expected<std::optional<RenderSequence>> parse_render_sequence(const ParsedArguments& given, const std::string& output,
                                                              bool has_script) {
  const std::string* every = given.value("--every");
  const std::string* turntable = given.value("--turntable");
  if (!every && !turntable) return std::optional<RenderSequence>{};
  const auto bad = [](const std::string& why) { return fail(ErrorKind::bad_input, why); };
  if (every && turntable) return bad("--every and --turntable are two kinds of sequence; give one");
  RenderSequence s;
  if (every) {
    char* end = nullptr;
    s.every_ms = std::strtod(every->c_str(), &end);
    if (every->empty() || *end != '\0' || !(s.every_ms >= 0.001 && s.every_ms <= 1e9))
      return bad("--every takes milliseconds of script time > 0, got " + quoted_printable(*every));
    if (!has_script) return bad("--every needs --script (pictures every MS of the script's time)");
  } else {
    char* end = nullptr;
    const long n = std::strtol(turntable->c_str(), &end, 10);
    if (turntable->empty() || *end != '\0' || n < 1 || n > kMaxSequencePictures)
      return bad("--turntable takes a number of pictures from 1 to " + std::to_string(kMaxSequencePictures) + ", got " +
                 quoted_printable(*turntable));
    s.turntable = static_cast<int>(n);
  }
  if (output.empty()) return bad("missing -o PATTERN (e.g. -o 'out_{frame:04}.png')");
  Expected<FramePattern> pattern = parse_frame_pattern(output);
  if (!pattern) return fail(pattern.error());
  s.pattern = *pattern;
  return std::optional<RenderSequence>(s);
}

Expected<std::vector<std::string>> sequence_paths(const RenderSequence& sequence, const std::string& script_path,
                                                  const std::vector<NamedFile>& inputs,
                                                  const std::vector<NamedFile>& other_outputs) {
  std::size_t count = static_cast<std::size_t>(sequence.turntable);
  if (sequence.every_ms > 0.0) {
    // Read here for its length; the render reads it again (a script is small next to a render).
    const Expected<EventScript> script = read_event_script_file(script_path);
    if (!script) return fail(script.error());
    count = pause_count(script->end_time_s(), sequence.every_ms / 1000.0);
    if (count > static_cast<std::size_t>(kMaxSequencePictures)) {
      char why[200];
      std::snprintf(why, sizeof why,
                    "--every %g over the script's %g s would write %zu pictures, more than the maximum of %d",
                    sequence.every_ms, script->end_time_s(), count, kMaxSequencePictures);
      return fail(ErrorKind::bad_input, why);
    }
  }
  std::vector<std::string> paths;
  std::vector<NamedFile> outputs = other_outputs;
  for (std::size_t k = 0; k < count; ++k) {
    paths.push_back(frame_path(sequence.pattern, static_cast<int>(k)));
    outputs.push_back({"-o (picture " + std::to_string(k) + ")", paths.back()});
  }
  if (Expected<void> distinct = check_distinct_files(inputs, outputs); !distinct) return fail(distinct.error());
  for (const std::string& path : paths)
    if (Expected<std::string> target = check_output_path(path); !target)
      return fail_with_prefix("-o: ", target.error());
  return paths;
}

int run_render_sequence(const RenderSequence& sequence, const std::vector<std::string>& paths, const std::string& model,
                        const std::string& state_out, HeadlessOptions options, std::ostream& out, std::ostream& err) {
  AtomicFileSet files;
  options.picture_every_s = sequence.every_ms / 1000.0;
  options.turntable_pictures = sequence.turntable;
  options.on_picture = [&](int frame, const Image& picture) -> Expected<void> {
    if (frame < 0 || static_cast<std::size_t>(frame) >= paths.size())
      return fail(ErrorKind::cannot_write, "the sequence drew more pictures than it counted");
    Expected<std::string> bytes = png_bytes(picture);
    if (!bytes) return fail(bytes.error());
    return files.add(paths[static_cast<std::size_t>(frame)], *bytes, "PNG");
  };
  const Expected<HeadlessPicture> drawn = render_headless(model, options);
  if (!drawn) return report(err, drawn.error());
  for (const std::string& warning : drawn->warnings)
    err << "quatview render: warning: " << printable(warning, 1024) << "\n";
  if (files.size() != paths.size())
    return report(err, Error{ErrorKind::cannot_write, "the sequence drew " + std::to_string(files.size()) +
                                                          " pictures of " + std::to_string(paths.size())});
  if (!state_out.empty())
    if (Expected<void> added = files.add(state_out, drawn->state_json, "STATE.json"); !added)
      return report(err, added.error());
  if (Expected<void> committed = files.commit(); !committed) return report(err, committed.error());
  for (const std::string& path : paths) out << printable(path, kPrintablePathBytes) << "\n";
  return 0;
}

}  // namespace qv
