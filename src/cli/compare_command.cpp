#include "cli/compare_command.h"

#include "cli/arg_parse.h"
#include "cli/picture_comparison.h"
#include "fileio/atomic_file.h"
#include "fileio/distinct_files.h"
#include "image/png_io.h"
#include "text/printable.h"

namespace qv {
namespace {

const ArgumentSpec& compare_arguments() {
  static const ArgumentSpec spec{
      {{"--diff", "", 1, "D.png",
        "when they differ, write the difference image here (the reference dimmed to\n"
        "grey, failing pixels red, tolerated differences dark orange)"},
       {"--threshold", "", 1, "LIST", "pixel=L,failing=P%,mean=L,max=L: set any of the thresholds (below)"},
       {"--json", "", 0, "", "print the measured values and thresholds as one JSON object"},
       {"--help", "-h", 0, "", "this text"}},
      /*single_dash_options=*/true,
      /*last_wins=*/true};
  return spec;
}

std::string usage() {
  return "usage: quatview compare A.png B.png [--diff D.png] [--json] [--threshold LIST]\n"
         "\n"
         "Compares picture A with the reference B and prints one line with the measured values.\n"
         "\n"
         "options:\n" +
         options_help(compare_arguments()) + "\n" + comparison_help() +
         "\n"
         "exit status: 0 the pictures match, 4 they differ, 2 bad arguments or a missing, unreadable or\n"
         "non-PNG file or pictures of different sizes, 3 the difference image could not be written\n";
}

int bad_input(std::ostream& err, const std::string& message) {
  err << "quatview compare: " << printable(message, 1024) << "\n";
  return 2;
}

}  // namespace

int run_compare_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const Expected<ParsedArguments> parsed = parse_arguments(args, compare_arguments());
  if (!parsed) return bad_input(err, parsed.error().message + "\n(see quatview compare --help)");
  const ParsedArguments& given = *parsed;
  if (given.has("--help")) {
    out << usage();
    return 0;
  }
  if (given.positional.size() != 2)
    return bad_input(err, "takes two pictures, A.png and the reference B.png (got " +
                              std::to_string(given.positional.size()) + ")\n(see quatview compare --help)");
  const std::string& a_path = given.positional[0];
  const std::string& b_path = given.positional[1];
  CompareTolerance tolerance;
  if (const std::string* v = given.value("--threshold")) {
    const Expected<CompareTolerance> t = parse_threshold(*v);
    if (!t) return bad_input(err, t.error().message);
    tolerance = *t;
  }
  const std::string diff_path = given.value_or("--diff", "");
  if (!diff_path.empty()) {
    if (Expected<void> distinct =
            check_distinct_files({{"A", a_path}, {"the reference B", b_path}}, {{"--diff", diff_path}});
        !distinct)
      return bad_input(err, distinct.error().message);
    if (Expected<std::string> target = check_output_path(diff_path); !target) {
      err << "quatview compare: --diff: " << printable(target.error().message, 1024) << "\n";
      return 3;
    }
  }
  const Expected<Image> a = read_png(a_path);
  if (!a) return bad_input(err, a.error().message);
  const Expected<Image> b = read_reference_png(b_path);
  if (!b) return bad_input(err, b.error().message);
  const Expected<CompareResult> result = compare_with_reference(*a, *b, b_path, tolerance);
  if (!result) return bad_input(err, result.error().message);
  if (given.has("--json")) {
    JsonWriter json;
    write_comparison_json(json, *result, tolerance, *a);
    out << json.str() << "\n";
  } else {
    out << result->summary << "\n";
  }
  if (result->pass) return 0;
  if (!diff_path.empty()) {
    if (Expected<void> written = write_png(diff_path, result->diff); !written) {
      err << "quatview compare: " << printable(written.error().message, 1024) << "\n";
      return 3;
    }
  }
  return kExitCodeDiffers;
}

}  // namespace qv
