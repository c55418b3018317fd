// render_sequence.h: `quatview render` writing a numbered set of pictures instead of one:
//   --every MS      with --script: a picture every MS milliseconds of script time, at 0, MS, 2 MS, ... up to
//                   the script's last t, each showing every line of t <= its time handled;
//   --turntable N   N pictures of a full turn about the view's up axis, picture k turned by 360° k / N.
// -o is then a pattern: "{frame}" becomes the picture's number from 0, "{frame:0W}" the number padded with
// zeros to W digits (W from 1 to 9), e.g. 'out_{frame:04}.png' -> out_0000.png, out_0001.png, ...; exactly
// one placeholder, anywhere in the path. At most kMaxSequencePictures pictures. Every name is checked
// against the inputs and the other outputs before anything is drawn, and the set is committed together
// (fileio/atomic_file_set.h): complete, or the command fails and no file is changed.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli/arg_parse.h"
#include "fileio/distinct_files.h"
#include "hosts/headless_render.h"

namespace qv {

constexpr int kMaxSequencePictures = 1000;

// The render options this file handles, for the render command's table (and so its --help).
const std::vector<OptionSpec>& render_sequence_options();
// The --help paragraph on the pattern and the maximum.
std::string render_sequence_help();

struct FramePattern {
  std::string before, after;  // the text around the placeholder
  int width = 0;              // digits, zero-padded; 0: as many as the number has
};

// A bad_input error unless `pattern` holds exactly one {frame} or {frame:0W} and no other brace.
Expected<FramePattern> parse_frame_pattern(const std::string& pattern);
std::string frame_path(const FramePattern& pattern, int frame);

struct RenderSequence {
  double every_ms = 0.0;  // --every
  int turntable = 0;      // --turntable
  FramePattern pattern;
};

// nullopt when neither --every nor --turntable is given. A bad_input error for a bad value, both at once,
// --every without a script, or a -o without its placeholder.
Expected<std::optional<RenderSequence>> parse_render_sequence(const ParsedArguments& given, const std::string& output,
                                                              bool has_script);

// The picture files, once each name is checked against `inputs` and `other_outputs` and as an output
// path: bad_input for too many pictures, a collision or a malformed script, cannot_write for a refused
// output. Before anything is drawn.
Expected<std::vector<std::string>> sequence_paths(const RenderSequence& sequence, const std::string& script_path,
                                                  const std::vector<NamedFile>& inputs,
                                                  const std::vector<NamedFile>& other_outputs);

// Draws the pictures into `paths` (from sequence_paths), commits them together with STATE.json (when
// `state_out` is not empty), prints each path; returns the exit code (0, 1 no OpenGL, 2 bad input, 3
// cannot write).
int run_render_sequence(const RenderSequence& sequence, const std::vector<std::string>& paths, const std::string& model,
                        const std::string& state_out, HeadlessOptions options, std::ostream& out, std::ostream& err);

}  // namespace qv
