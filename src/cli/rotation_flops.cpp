#include "cli/rotation_subcommands.h"

#include <cstdio>
#include <string>

#include "cli/rotation_cli_args.h"
#include "json/json_writer.h"
#include "math/flop_count.h"
#include "math/representation_storage.h"

namespace qv {

Expected<void> rotation_flops(const std::vector<std::string>& args, std::ostream& out) {
  const Expected<ParsedArguments> parsed = rotation_arguments(args, {});
  if (!parsed) return fail(parsed.error());
  const ParsedArguments& a = *parsed;
  if (Expected<void> counted = require_positionals(a, 0, "flops", "no arguments"); !counted) return counted;
  std::vector<OperationFlops> counts = count_rotation_flops();
  std::vector<RepresentationStorage> storage = representation_storage();
  const char* note =
      "counted by running the same templated code (math/rotation_ops.h, GLM's operators) on a scalar type that "
      "counts * and / as mul, + and - as add; sin and cos are given, negation is free";
  const char* axis_angle_note =
      "axis_angle_vector counts the lecture's own formula v + sin(phi) r x v + (1 - cos(phi)) r x (r x v): two "
      "cross products (6 mul, 3 add each), two vector scalings (3 mul each), 1 - cos(phi) (1 add) and two vector "
      "sums (3 add each) = 31; the slide's 40 is given without a derivation and is not what this formula costs";
  const char* storage_note = "floats = sizeof of the GLM type that stores the representation / sizeof(float)";
  if (a.has("--json")) {
    JsonWriter json;
    json.begin_object();
    for (const OperationFlops& op : counts) {
      json.key(op.key).begin_object();
      json.key("mul").value(op.counted.mul);
      json.key("add").value(op.counted.add);
      json.key("total").value(op.counted.total());
      if (op.lecture) {
        json.key("lecture").value(*op.lecture);
      } else {
        json.key("lecture").null();
      }
      json.key("code").value(op.description);
      json.end_object();
    }
    json.key("note").value(note);
    json.key("axis_angle_note").value(axis_angle_note);
    json.key("storage").begin_object();
    for (const RepresentationStorage& r : storage) {
      json.key(r.key).begin_object();
      json.key("floats").value(r.floats);
      if (r.lecture) {
        json.key("lecture").value(*r.lecture);
      } else {
        json.key("lecture").null();
      }
      json.key("stored_as").value(r.stored_as);
      json.end_object();
    }
    json.key("note").value(storage_note);
    json.end_object();
    json.end_object();
    out << json.str();
    return {};
  }
  out << "operation              mul  add  total  lecture   code\n";
  for (const OperationFlops& op : counts) {
    char line[160];
    std::snprintf(line, sizeof line, "%-21s %4lld %4lld %6lld  %7s   ", op.key, op.counted.mul, op.counted.add,
                  op.counted.total(), op.lecture ? std::to_string(*op.lecture).c_str() : "-");
    out << line << op.description << "\n";
  }
  out << "(" << note << ";\n " << axis_angle_note << ")\n";
  out << "\nrepresentation      floats  lecture   stored as\n";
  for (const RepresentationStorage& r : storage) {
    char line[160];
    std::snprintf(line, sizeof line, "%-19s %6d  %7s   ", r.key, r.floats,
                  r.lecture ? std::to_string(*r.lecture).c_str() : "-");
    out << line << r.stored_as << "\n";
  }
  out << "(" << storage_note << ")\n";
  return {};
}

}  // namespace qv
