#include "report/quaternion_algebra_report.h"

#include <cmath>

#include "report/matrix_print.h"
#include "report/text_number.h"

namespace qv {

namespace {

// "(name)" padded to the label column.
std::string label(const std::string& name) {
  return name.size() < 13 ? name + std::string(13 - name.size(), ' ') : name + " ";
}

}  // namespace

std::string algebraic_form(const glm::dquat& q) {
  const double values[4] = {q.w, q.x, q.y, q.z};
  const char* units[4] = {"", "i", "j", "k"};
  std::string out;
  for (int n = 0; n < 4; ++n) {
    std::string number = format_text_number(values[n]);
    if (number == "0") continue;
    const bool negative = number[0] == '-';
    if (negative) number.erase(0, 1);
    if (n > 0 && number == "1") number.clear();  // "k", not "1k"
    if (out.empty()) {
      out = (negative ? "-" : "") + number + units[n];
    } else {
      out += (negative ? " - " : " + ") + number + units[n];
    }
  }
  return out.empty() ? "0" : out;
}

void write_quaternion_result(JsonWriter& json, const QuaternionOperationInfo& info, const QuaternionResult& result) {
  json.key("operation").value(info.name);
  json.key("formula").value(info.formula);
  json.key("operands").begin_array();
  for (const glm::dquat& q : result.operands) json_quat(json, q);
  json.end_array();
  if (info.operation == QuaternionOperation::scale) json.key("scalar").value(result.scalar);
  if (info.operation == QuaternionOperation::mul) {
    json.key("partial_products").begin_array();
    for (const glm::dquat& q : result.partial_products) json_quat(json, q);
    json.end_array();
  }
  json.key("result");
  json_quat(json, result.value);
  json.key("is_scalar").value(result.is_scalar);
}

void print_quaternion_result(std::ostream& out, const QuaternionOperationInfo& info,
                             const std::vector<std::string>& operands, const QuaternionResult& result) {
  out << "operation    " << info.name << ": " << info.formula << "\n";
  const size_t first = info.operation == QuaternionOperation::scale ? 1 : 0;
  if (first) out << "s            " << format_text_number(result.scalar) << "\n";
  for (size_t n = 0; n < result.operands.size(); ++n) {
    const std::string form = algebraic_form(result.operands[n]);
    out << label("q" + std::to_string(n + 1)) << form;
    if (operands[n + first] != form) out << "   (" << operands[n + first] << ")";  // "quat:1,2,3,4", not "i (i)"
    out << "\n";
  }
  if (info.operation == QuaternionOperation::mul && result.partial_products.size() > 1) {
    std::string product = "q1";
    for (size_t n = 1; n < result.partial_products.size(); ++n) {
      product += " q" + std::to_string(n + 1);
      out << label(product) << algebraic_form(result.partial_products[n]) << "\n";
    }
  }
  if (result.is_scalar) {
    out << "result       " << format_text_number(result.value.w) << "   (a real number: the quaternion "
        << format_text_number(result.value.w) << " + 0i + 0j + 0k)\n";
  } else {
    out << "result       " << algebraic_form(result.value) << "   (w, x, y, z = " << text_quat(result.value) << ")\n";
  }
}

}  // namespace qv
