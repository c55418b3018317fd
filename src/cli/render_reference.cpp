#include "cli/render_reference.h"

#include <cstdlib>

#include "cli/picture_comparison.h"
#include "fileio/atomic_file_set.h"
#include "image/png_io.h"
#include "json/json_writer.h"
#include "text/printable.h"

namespace qv {
namespace {

int report(std::ostream& err, const Error& error) {
  err << "quatview render: " << printable(error.message, 1024) << "\n";
  return exit_code_of(error.kind);
}

void write_trace_json(JsonWriter& json, const TraceComparison& c, const std::vector<TraceSample>& actual,
                      double tolerance_deg) {
  json.begin_object();
  json.key("match").value(c.pass);
  json.key("compared").value(static_cast<unsigned long long>(c.compared));
  json.key("max_angle_deg").value(c.max_angle_deg);
  json.key("tolerance_deg").value(tolerance_deg);
  json.key("first_difference");
  if (c.first_difference < 0) {
    json.null();
  } else {
    json.begin_object();
    json.key("sample").value(c.first_difference + 1);
    if (static_cast<std::size_t>(c.first_difference) < actual.size()) {
      const TraceSample& s = actual[static_cast<std::size_t>(c.first_difference)];
      json.key("line").value(s.line);
      json.key("t").value(s.t_s);
      json.key("event").value(s.event);
    }
    json.end_object();
  }
  json.key("summary").value(c.summary);
  json.end_object();
}

}  // namespace

const std::vector<OptionSpec>& render_reference_options() {
  static const std::vector<OptionSpec> options{
      {"--reference", "", 1, "REF.png",
       "compare the picture with REF.png (below); -o, --diff and --trace are then\n"
       "written only when a comparison fails"},
      {"--diff", "", 1, "D.png", "with --reference: the difference image, written only when it fails"},
      {"--threshold", "", 1, "LIST", "with --reference: pixel=L,failing=P%,mean=L,max=L (below)"},
      {"--trace", "", 1, "TRACE.jsonl",
       "with --script: write the trackball's state after every script line (t,\n"
       "orientation quaternion, mode, spinning) as JSON Lines"},
      {"--reference-trace", "", 1, "REF.jsonl", "with --script: compare that trace with a stored one (below)"},
      {"--trace-tolerance-deg", "", 1, "DEG", "largest orientation difference of a matching trace sample"},
      {"--json", "", 0, "", "with a reference: print the measured values as one JSON object"},
  };
  return options;
}

std::string render_reference_help() {
  char tolerance[64];
  std::snprintf(tolerance, sizeof tolerance, "%g", kDefaultTraceToleranceDeg);
  return comparison_help() +
         "\n"
         "A trace matches its reference when every sample is of the same script line (t and event), has the\n"
         "same mode and spinning flag, and its orientation is within --trace-tolerance-deg (default " +
         std::string(tolerance) +
         ")\n"
         "of the reference's, measured as the angle between the rotations (q and -q are the same). The\n"
         "first sample that differs is named with the difference. Each comparison prints one line;\n"
         "exit 0 when all match, 4 when one differs (see docs/testing-your-models.md).\n";
}

Expected<RenderReference> parse_render_reference(const ParsedArguments& given, bool has_script) {
  RenderReference r;
  r.reference = given.value_or("--reference", "");
  r.diff = given.value_or("--diff", "");
  r.trace = given.value_or("--trace", "");
  r.reference_trace = given.value_or("--reference-trace", "");
  r.json = given.has("--json");
  const auto bad = [](const std::string& why) { return fail(ErrorKind::bad_input, why); };
  if (const std::string* v = given.value("--threshold")) {
    if (r.reference.empty()) return bad("--threshold needs --reference");
    Expected<CompareTolerance> t = parse_threshold(*v);
    if (!t) return fail(t.error());
    r.tolerance = *t;
  }
  if (const std::string* v = given.value("--trace-tolerance-deg")) {
    if (r.reference_trace.empty()) return bad("--trace-tolerance-deg needs --reference-trace");
    char* end = nullptr;
    const double deg = std::strtod(v->c_str(), &end);
    if (v->empty() || *end != '\0' || !(deg >= 0.0 && deg <= 180.0))
      return bad("--trace-tolerance-deg takes degrees from 0 to 180, got " + quoted_printable(*v));
    r.trace_tolerance_deg = deg;
  }
  if (!r.diff.empty() && r.reference.empty()) return bad("--diff needs --reference");
  if (r.json && !r.compares()) return bad("--json needs --reference or --reference-trace");
  if (r.needs_trace() && !has_script)
    return bad(std::string(r.trace.empty() ? "--reference-trace" : "--trace") +
               " needs --script (a trace samples the trackball after each script line)");
  return r;
}

void add_reference_files(const RenderReference& r, std::vector<NamedFile>& inputs, std::vector<NamedFile>& outputs) {
  if (!r.reference.empty()) inputs.push_back({"--reference", r.reference});
  if (!r.reference_trace.empty()) inputs.push_back({"--reference-trace", r.reference_trace});
  if (!r.diff.empty()) outputs.push_back({"--diff", r.diff});
  if (!r.trace.empty()) outputs.push_back({"--trace", r.trace});
}

Expected<LoadedReferences> load_references(const RenderReference& r) {
  LoadedReferences loaded;
  if (!r.reference.empty()) {
    Expected<Image> picture = read_reference_png(r.reference);
    if (!picture) return fail(picture.error());
    loaded.picture = std::move(*picture);
  }
  if (!r.reference_trace.empty()) {
    Expected<std::vector<TraceSample>> trace = read_trace_file(r.reference_trace);
    if (!trace) return fail_with_prefix("--reference-trace: ", trace.error());
    loaded.trace = std::move(*trace);
  }
  return loaded;
}

int finish_render_reference(const RenderReference& r, const LoadedReferences& loaded, const std::string& output,
                            const std::string& state_out, const HeadlessPicture& picture, std::ostream& out,
                            std::ostream& err) {
  // --- Compare (a reference of another size is bad input: exit 2, nothing written) ---
  std::optional<CompareResult> compared;
  if (loaded.picture) {
    Expected<CompareResult> c = compare_with_reference(picture.image, *loaded.picture, r.reference, r.tolerance);
    if (!c) return report(err, c.error());
    compared = std::move(*c);
  }
  std::optional<TraceComparison> traced;
  if (loaded.trace) traced = compare_traces(picture.trace, *loaded.trace, r.trace_tolerance_deg);
  const bool differs = (compared && !compared->pass) || (traced && !traced->pass);

  // --- Write: the pictures always without a reference, else only when something differs; STATE.json
  // always; all or none ---
  std::vector<std::string> written;
  AtomicFileSet files;
  const auto add_png = [&](const std::string& path, const Image& image) -> Expected<void> {
    Expected<std::string> bytes = png_bytes(image);
    if (!bytes) return fail(bytes.error());
    return files.add(path, *bytes, "PNG");
  };
  Expected<void> added{};
  if (!r.compares() || differs) {
    if (!output.empty()) added = add_png(output, picture.image);
    if (added && !r.diff.empty() && compared) added = add_png(r.diff, compared->diff);
    if (added && !r.trace.empty()) added = files.add(r.trace, format_trace(picture.trace), "trace");
    for (const std::string& path : {output, compared ? r.diff : std::string(), r.trace})
      if (!path.empty()) written.push_back(path);
  }
  if (added && !state_out.empty()) added = files.add(state_out, picture.state_json, "STATE.json");
  if (added && files.size() > 0) added = files.commit();
  if (!added) return report(err, added.error());

  // --- Report ---
  if (r.json) {
    JsonWriter json;
    json.begin_object();
    if (compared) {
      json.key("picture");
      write_comparison_json(json, *compared, r.tolerance, picture.image);
    }
    if (traced) {
      json.key("trace");
      write_trace_json(json, *traced, picture.trace, r.trace_tolerance_deg);
    }
    json.key("written").begin_array();
    for (const std::string& path : written) json.value(path);
    json.end_array();
    json.end_object();
    out << json.str() << "\n";
  } else {
    if (compared) out << "reference " << quoted_printable(r.reference) << ": " << compared->summary << "\n";
    if (traced) out << "reference trace " << quoted_printable(r.reference_trace) << ": " << traced->summary << "\n";
    for (const std::string& path : written) out << printable(path, kPrintablePathBytes) << "\n";
  }
  return differs ? kExitCodeDiffers : 0;
}

}  // namespace qv
