#include <glm/gtc/quaternion.hpp>

#include "cli/rotation_cli_args.h"
#include "cli/rotation_subcommands.h"
#include "json/json_writer.h"
#include "math/quaternion.h"
#include "math/rotation_spec.h"
#include "report/rotation_explain.h"
#include "report/rotation_report.h"

namespace qv {

Expected<void> rotation_convert(const std::vector<std::string>& args, std::ostream& out) {
  const Expected<ParsedArguments> parsed = rotation_arguments(args, {{"--explain", "", 0, "", ""}});
  if (!parsed) return fail(parsed.error());
  const ParsedArguments& a = *parsed;
  if (Expected<void> counted = require_positionals(a, 1, "convert", "one SPEC"); !counted) return counted;
  const Expected<ParsedRotation> spec_parsed = parse_rotation_spec(a.positional[0]);
  if (!spec_parsed) return fail(spec_parsed.error());
  const ParsedRotation& spec = *spec_parsed;
  bool explain = a.has("--explain");
  if (explain && !spec.typed_matrix) {
    return usage_error("--explain decomposes a matrix: give a matrix: or basis: SPEC, not \"" + a.positional[0] + "\"");
  }
  const glm::dquat& q = spec.rotation;
  // A quaternion typed with the other sign than the canonical one is shown as typed: -q is q's rotation.
  const bool typed_other_sign = a.positional[0].rfind("quat:", 0) == 0 && canonical(q) != q;
  if (a.has("--json")) {
    JsonWriter json;
    json.begin_object();
    json.key("input").value(a.positional[0]);
    if (typed_other_sign) write_typed_quaternion(json, q);
    write_rotation_report(json, q);
    if (explain) {
      json.key("explain").begin_object();
      write_trace_explanation(json, *spec.typed_matrix);
      json.end_object();
    }
    json.end_object();
    out << json.str();
  } else {
    out << "input        " << a.positional[0] << "\n";
    if (typed_other_sign) print_typed_quaternion(out, q);
    if (explain) print_trace_explanation(out, *spec.typed_matrix);
    write_rotation_table(out, q);
  }
  return {};
}

}  // namespace qv
