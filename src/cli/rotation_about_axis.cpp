#include <optional>

#include "cli/rotation_cli_args.h"
#include "cli/rotation_subcommands.h"
#include "json/json_writer.h"
#include "math/axis_angle.h"
#include "math/rotation_spec.h"
#include "report/line_rotation_report.h"

namespace qv {

Expected<void> rotation_about_axis(const std::vector<std::string>& args, std::ostream& out) {
  const Expected<ParsedArguments> parsed =
      rotation_arguments(args, {{"--point", "", 1, "", ""}, {"--axis", "", 1, "", ""}, {"--angle", "", 1, "", ""}});
  if (!parsed) return fail(parsed.error());
  const ParsedArguments& a = *parsed;
  if (Expected<void> counted = require_positionals(a, 0, "about-axis", "only options"); !counted) return counted;
  if (!a.has("--axis") || !a.has("--angle")) {
    return usage_error("'about-axis' needs --axis x,y,z and --angle DEG (and optionally --point x,y,z)");
  }
  glm::dvec3 point(0.0);
  if (a.has("--point")) {
    const Expected<glm::dvec3> given = parse_vector(*a.value("--point"), "--point");
    if (!given) return fail(given.error());
    point = *given;
  }
  const Expected<glm::dvec3> given_axis = parse_vector(*a.value("--axis"), "--axis");
  if (!given_axis) return fail(given_axis.error());
  glm::dvec3 axis = *given_axis;
  std::optional<double> angle_deg = parse_number(*a.value("--angle"));
  if (!angle_deg) return usage_error("--angle \"" + *a.value("--angle") + "\": not a finite number of degrees");
  std::optional<glm::dvec3> unit_axis = try_unit_vector(axis);
  if (!unit_axis) return usage_error("--axis \"" + *a.value("--axis") + "\": zero length");
  glm::dvec3 unit = *unit_axis;
  const LineRotation line = compute_line_rotation(point, unit, *angle_deg);
  if (!line.finite) return usage_error("--point is too large: the matrix overflows a double");
  if (a.has("--json")) {
    JsonWriter json;
    json.begin_object();
    write_line_rotation(json, line);
    json.end_object();
    out << json.str();
  } else {
    print_line_rotation(out, line);
  }
  return {};
}

}  // namespace qv
