#include <charconv>

#include "cli/rotation_cli_args.h"
#include "cli/rotation_subcommands.h"
#include "json/json_writer.h"
#include "math/interpolation_path.h"
#include "math/named_euler.h"
#include "math/quaternion.h"
#include "math/rotation_spec.h"
#include "report/interpolation_report.h"
#include "text/printable.h"

namespace qv {

namespace {

const char* kMethods = "euler:SEQ, rpy, ypr, matrix, nlerp, slerp or bezier";

// --method's text -> the method (and for Euler lerps the convention), or an error naming the option.
Expected<void> parse_method(const std::string& method, PathRequest& request) {
  if (const NamedEulerConvention* named = find_named_euler_convention(method)) {
    request.method = PathMethod::euler;
    request.convention = named->convention;
    return {};
  }
  if (method.rfind("euler:", 0) == 0) {
    request.convention = parse_euler_convention(method.substr(6));
    if (!request.convention) {
      return usage_error("--method \"" + method +
                         "\": unknown Euler sequence (three of X, Y, Z, neighbours different)");
    }
    request.method = PathMethod::euler;
    return {};
  }
  const std::pair<const char*, PathMethod> others[] = {{"matrix", PathMethod::matrix},
                                                       {"nlerp", PathMethod::nlerp},
                                                       {"slerp", PathMethod::slerp},
                                                       {"bezier", PathMethod::bezier}};
  for (const auto& [name, kind] : others) {
    if (method == name) {
      request.method = kind;
      return {};
    }
  }
  return usage_error("--method \"" + method + "\": expected " + kMethods);
}

}  // namespace

Expected<void> rotation_interpolate(const std::vector<std::string>& args, std::ostream& out) {
  const Expected<ParsedArguments> parsed = rotation_arguments(args, {{"--method", "", 1, "", ""},
                                                                     {"--steps", "", 1, "", ""},
                                                                     {"--controls", "", 2, "", ""},
                                                                     {"--long-way", "", 0, "", ""},
                                                                     {"--explain", "", 0, "", ""}});
  if (!parsed) return fail(parsed.error());
  const ParsedArguments& a = *parsed;
  if (Expected<void> counted = require_positionals(a, 2, "interpolate", "FROM and TO"); !counted) return counted;
  PathRequest request;
  const Expected<ParsedRotation> from = parse_rotation_spec(a.positional[0]);
  if (!from) return fail(from.error());
  request.from = *from;
  const Expected<ParsedRotation> to = parse_rotation_spec(a.positional[1]);
  if (!to) return fail(to.error());
  request.to = *to;
  if (!a.has("--method")) return usage_error(std::string("'interpolate' needs --method ") + kMethods);
  const std::string method = *a.value("--method");
  if (Expected<void> known = parse_method(method, request); !known) return known;
  if (a.has("--steps")) {
    const std::string& text = *a.value("--steps");
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), request.steps);
    if (ec != std::errc() || end != text.data() + text.size() || request.steps < 1 || request.steps > 10000) {
      return usage_error("--steps \"" + text + "\": expected a whole number from 1 to 10000");
    }
  }
  if (a.has("--controls") && request.method != PathMethod::bezier) {
    return usage_error("--controls belongs to --method bezier");
  }
  if (a.has("--long-way") && request.method != PathMethod::slerp) {
    return usage_error("--long-way belongs to --method slerp");
  }
  const bool explain = a.has("--explain");
  if (explain && request.method != PathMethod::slerp && request.method != PathMethod::nlerp) {
    return usage_error("--explain works the quaternions of slerp and nlerp through: use --method slerp or nlerp");
  }
  request.arc = a.has("--long-way") ? SlerpArc::literal : SlerpArc::shortest;
  InterpolationLabels labels{a.positional[0], a.positional[1], method, {}, explain};
  if (request.method == PathMethod::bezier) {
    if (!a.has("--controls")) return usage_error("--method bezier needs --controls B C: the two middle control points");
    labels.controls = a.values("--controls");
    for (size_t n = 0; n < 2; ++n) {
      const Expected<glm::dquat> control = parse_rotation(labels.controls[n]);
      if (!control) return fail(control.error());
      request.controls[n] = normalize_or_identity(*control);
    }
  }
  const Expected<InterpolationPath> path = sample_interpolation(request);
  if (!path) {
    return fail_with_prefix(
        "FROM \"" + printable(a.positional[0], 80) + "\" to TO \"" + printable(a.positional[1], 80) + "\": ",
        path.error());
  }
  if (a.has("--json")) {
    JsonWriter json;
    json.begin_object();
    write_interpolation(json, request, *path, labels);
    json.end_object();
    out << json.str();
  } else {
    print_interpolation(out, request, *path, labels);
  }
  return {};
}

}  // namespace qv
