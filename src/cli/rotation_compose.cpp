#include <glm/gtc/quaternion.hpp>

#include "cli/rotation_cli_args.h"
#include "cli/rotation_subcommands.h"
#include "json/json_writer.h"
#include "math/quaternion.h"
#include "report/rotation_explain.h"
#include "report/rotation_report.h"

namespace qv {

Expected<void> rotation_compose(const std::vector<std::string>& args, std::ostream& out) {
  const Expected<ParsedArguments> parsed = rotation_arguments(args, {{"--explain", "", 0, "", ""}});
  if (!parsed) return fail(parsed.error());
  const ParsedArguments& a = *parsed;
  if (a.positional.size() < 2) return usage_error("'compose' takes two or more SPECs");
  bool explain = a.has("--explain");
  if (explain && a.positional.size() != 2) {
    return usage_error("--explain shows one product: give exactly two SPECs, got " +
                       std::to_string(a.positional.size()));
  }
  std::vector<glm::dquat> factors;
  glm::dquat product(1.0, 0.0, 0.0, 0.0);
  for (const std::string& spec : a.positional) {
    const Expected<glm::dquat> factor = parse_rotation(spec);
    if (!factor) return fail(factor.error());
    factors.push_back(*factor);
    product = factors.back() * product;
  }
  product = normalize_or_identity(product);  // n products drift by n ulps; renormalise once
  const char* order = "the first SPEC is applied first: R = Rn ... R2 R1";
  if (a.has("--json")) {
    JsonWriter json;
    json.begin_object();
    json.key("inputs").begin_array();
    for (const std::string& spec : a.positional) json.value(spec);
    json.end_array();
    json.key("order").value(order);
    write_rotation_report(json, product);
    if (explain) {
      json.key("explain").begin_object();
      write_product_explanation(json, factors[0], factors[1]);
      json.end_object();
    }
    json.end_object();
    out << json.str();
  } else {
    out << "order        " << order << "\n";
    for (size_t i = 0; i < a.positional.size(); ++i) {
      out << "R" << i + 1 << std::string(i + 1 < 10 ? 11 : 10, ' ') << a.positional[i] << "\n";
    }
    if (explain) print_product_explanation(out, factors[0], factors[1]);
    write_rotation_table(out, product);
  }
  return {};
}

}  // namespace qv
