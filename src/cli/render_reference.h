// render_reference.h: `quatview render` as a test of your own model. --reference REF.png compares the
// picture with a stored one (cli/picture_comparison.h), --trace TRACE.jsonl writes the trackball's
// trajectory through the script and --reference-trace REF.jsonl compares it with a stored one
// (scripts/trajectory_trace.h). F3D's convention: with a reference, the outputs (-o, --diff, --trace) are
// written only when a comparison fails, all together (fileio/atomic_file_set.h), so a passing run leaves
// nothing behind and a failing one everything needed to look at it.
// Exit codes: 0 every comparison matches, 4 one differs, 2 a reference that is missing, unreadable, not a
// PNG, of another size or a malformed trace, 3 an output that cannot be written.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "cli/arg_parse.h"
#include "fileio/distinct_files.h"
#include "hosts/headless_render.h"
#include "image/image_compare.h"
#include "scripts/trajectory_trace.h"

namespace qv {

// The render options this file handles, for the render command's table (and so its --help).
const std::vector<OptionSpec>& render_reference_options();
// The --help paragraph on these options: the metrics, the trace tolerance, when outputs are written.
std::string render_reference_help();

struct RenderReference {
  std::string reference;        // --reference REF.png
  std::string diff;             // --diff D.png
  std::string trace;            // --trace TRACE.jsonl
  std::string reference_trace;  // --reference-trace REF.jsonl
  bool json = false;
  CompareTolerance tolerance;
  double trace_tolerance_deg = kDefaultTraceToleranceDeg;

  bool compares() const { return !reference.empty() || !reference_trace.empty(); }
  bool needs_trace() const { return !trace.empty() || !reference_trace.empty(); }
};

// The options as given, checked among themselves and against the script (`has_script`): --diff needs
// --reference, a trace needs a script, --json a reference. A bad_input error otherwise.
Expected<RenderReference> parse_render_reference(const ParsedArguments& given, bool has_script);

// Adds the references to `inputs` and --diff and --trace to `outputs` for the collision checks.
void add_reference_files(const RenderReference& r, std::vector<NamedFile>& inputs, std::vector<NamedFile>& outputs);

// The references, read before the (slow) render so a missing one fails at once.
struct LoadedReferences {
  std::optional<Image> picture;
  std::optional<std::vector<TraceSample>> trace;
};
Expected<LoadedReferences> load_references(const RenderReference& r);

// After the render: compares, prints one line per comparison (or --json), writes the outputs when they
// are due, and returns the exit code. `output` is -o (may be empty with a reference); `state_out`
// (--state-out, may be empty) is written whether or not the comparisons match, together with the rest.
int finish_render_reference(const RenderReference& r, const LoadedReferences& loaded, const std::string& output,
                            const std::string& state_out, const HeadlessPicture& picture, std::ostream& out,
                            std::ostream& err);

}  // namespace qv
