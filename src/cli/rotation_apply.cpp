#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "cli/rotation_cli_args.h"
#include "cli/rotation_subcommands.h"
#include "json/json_writer.h"
#include "math/quaternion.h"
#include "math/quaternion_sandwich.h"
#include "math/rotation_matrix.h"
#include "report/matrix_print.h"
#include "report/rotation_report.h"
#include "report/sandwich_report.h"

namespace qv {

Expected<void> rotation_apply(const std::vector<std::string>& args, std::ostream& out) {
  const Expected<ParsedArguments> parsed = rotation_arguments(args, {{"--explain", "", 0, "", ""}});
  if (!parsed) return fail(parsed.error());
  const ParsedArguments& a = *parsed;
  if (Expected<void> counted = require_positionals(a, 2, "apply", "SPEC and x,y,z"); !counted) return counted;
  const Expected<glm::dquat> rotation = parse_rotation(a.positional[0]);
  if (!rotation) return fail(rotation.error());
  const Expected<glm::dvec3> vector = parse_vector(a.positional[1], "vector");
  if (!vector) return fail(vector.error());
  const glm::dquat q = normalize_or_identity(*rotation);  // keeps the typed sign: the sandwich shows -q works too
  const glm::dvec3 v = *vector;
  const glm::dvec3 rotated = quat_to_matrix(q) * v;
  if (!std::isfinite(rotated.x) || !std::isfinite(rotated.y) || !std::isfinite(rotated.z)) {
    return usage_error("the rotated vector overflows a double");
  }
  const bool explain = a.has("--explain");
  const QuaternionSandwich sandwich = quaternion_sandwich(q, v);
  if (explain && !sandwich_is_finite(sandwich)) {
    return usage_error("vector \"" + a.positional[1] + "\" is too large for --explain: a product overflows a double");
  }
  if (a.has("--json")) {
    JsonWriter json;
    json.begin_object();
    json.key("input").value(a.positional[0]);
    json.key("vector").numbers(&v[0], 3);
    json.key("rotated").numbers(&rotated[0], 3);
    write_rotation_report(json, q);
    if (explain) {
      json.key("explain").begin_object();
      write_sandwich_explanation(json, sandwich);
      json.end_object();
    }
    json.end_object();
    out << json.str();
  } else {
    out << "vector       " << text_vector(v) << "\n";
    out << "rotated      " << text_vector(rotated) << "   (R v)\n";
    if (explain) print_sandwich_explanation(out, sandwich);
  }
  return {};
}

}  // namespace qv
