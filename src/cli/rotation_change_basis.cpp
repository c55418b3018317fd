#include "cli/rotation_cli_args.h"
#include "cli/rotation_subcommands.h"
#include "json/json_writer.h"
#include "math/rotation_matrix.h"
#include "math/rotation_spec.h"
#include "report/change_basis_report.h"

namespace qv {

Expected<void> rotation_change_basis(const std::vector<std::string>& args, std::ostream& out) {
  const Expected<ParsedArguments> parsed = rotation_arguments(args, {});
  if (!parsed) return fail(parsed.error());
  const ParsedArguments& a = *parsed;
  if (Expected<void> counted = require_positionals(a, 2, "change-basis", "SPEC and x,y,z"); !counted) return counted;
  const Expected<ParsedRotation> spec = parse_rotation_spec(a.positional[0]);
  if (!spec) return fail(spec.error());
  const Expected<glm::dvec3> point = parse_vector(a.positional[1], "point");
  if (!point) return fail(point.error());
  const ChangeBasis c =
      compute_change_basis(a.positional[0], quat_to_matrix(spec->rotation), spec->typed_matrix, *point);
  if (!c.finite) {
    return usage_error("the point \"" + a.positional[1] + "\" is too large: its coordinates overflow a double");
  }
  if (a.has("--json")) {
    JsonWriter json;
    json.begin_object();
    write_change_basis(json, c);
    json.end_object();
    out << json.str();
  } else {
    print_change_basis(out, c);
  }
  return {};
}

}  // namespace qv
