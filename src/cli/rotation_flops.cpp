#include "cli/rotation_cli_args.h"
#include "cli/rotation_subcommands.h"
#include "json/json_writer.h"
#include "math/flop_count.h"
#include "math/representation_storage.h"
#include "report/flops_report.h"

namespace qv {

Expected<void> rotation_flops(const std::vector<std::string>& args, std::ostream& out) {
  const Expected<ParsedArguments> parsed = rotation_arguments(args, {});
  if (!parsed) return fail(parsed.error());
  const ParsedArguments& a = *parsed;
  if (Expected<void> counted = require_positionals(a, 0, "flops", "no arguments"); !counted) return counted;
  const std::vector<OperationFlops> counts = count_rotation_flops();
  const std::vector<RepresentationStorage> storage = representation_storage();
  if (a.has("--json")) {
    JsonWriter json;
    json.begin_object();
    write_flops(json, counts, storage);
    json.end_object();
    out << json.str();
  } else {
    print_flops(out, counts, storage);
  }
  return {};
}

}  // namespace qv
