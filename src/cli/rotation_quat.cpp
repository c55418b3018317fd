#include <string>
#include <vector>

#include "cli/rotation_cli_args.h"
#include "cli/rotation_subcommands.h"
#include "json/json_writer.h"
#include "math/quaternion_algebra.h"
#include "report/quaternion_algebra_report.h"
#include "text/printable.h"

namespace qv {

namespace {

std::string operation_names() {
  std::string names;
  for (const QuaternionOperationInfo& info : quaternion_operations())
    names += (names.empty() ? "" : ", ") + std::string(info.name);
  return names;
}

}  // namespace

Expected<void> rotation_quat(const std::vector<std::string>& args, std::ostream& out) {
  const Expected<ParsedArguments> parsed = rotation_arguments(args, {});
  if (!parsed) return fail(parsed.error());
  const ParsedArguments& a = *parsed;
  if (a.positional.empty()) return usage_error("'quat' needs an operation: " + operation_names());
  const QuaternionOperationInfo* info = find_quaternion_operation(a.positional[0]);
  if (!info) {
    return usage_error("'quat' has no operation \"" + printable(a.positional[0], 80) + "\" (" + operation_names() +
                       ")");
  }
  const std::vector<std::string> operands(a.positional.begin() + 1, a.positional.end());
  const Expected<QuaternionResult> result = evaluate_quaternion_operation(*info, operands);
  if (!result) return fail_with_prefix(std::string("quat ") + info->name + ": ", result.error());
  if (a.has("--json")) {
    JsonWriter json;
    json.begin_object();
    write_quaternion_result(json, *info, *result);
    json.end_object();
    out << json.str();
  } else {
    print_quaternion_result(out, *info, operands, *result);
  }
  return {};
}

}  // namespace qv
