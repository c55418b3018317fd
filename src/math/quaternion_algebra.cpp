#include "math/quaternion_algebra.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "math/quaternion.h"
#include "math/rotation_spec.h"
#include "text/printable.h"

namespace qv {

namespace {

// How far |q| may be from 1 for q to count as a rotation: the tolerance a typed matrix gets.
constexpr double kUnitNormTolerance = 1e-6;

struct NamedUnit {
  const char* token;
  glm::dquat value;  // (w, x, y, z)
};

const NamedUnit kUnits[] = {
    {"1", {1.0, 0.0, 0.0, 0.0}},   {"i", {0.0, 1.0, 0.0, 0.0}},   {"j", {0.0, 0.0, 1.0, 0.0}},
    {"k", {0.0, 0.0, 0.0, 1.0}},   {"-1", {-1.0, 0.0, 0.0, 0.0}}, {"-i", {0.0, -1.0, 0.0, 0.0}},
    {"-j", {0.0, 0.0, -1.0, 0.0}}, {"-k", {0.0, 0.0, 0.0, -1.0}},
};

tl::unexpected<Error> bad_operand(const std::string& what, std::string_view token, const std::string& why) {
  return fail(ErrorKind::bad_input, what + " \"" + printable(token, 80) + "\": " + why);
}

// Six significant digits: enough to say which number an error is about.
std::string short_number(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

Expected<glm::dquat> finite_result(const glm::dquat& q, const char* operation) {
  if (is_finite(q)) return q;
  return fail(ErrorKind::bad_input, std::string("the result of '") + operation + "' overflows a double");
}

}  // namespace

Expected<glm::dquat> parse_quaternion_factor(std::string_view token, const std::string& what) {
  for (const NamedUnit& unit : kUnits) {
    if (token == unit.token) return unit.value;
  }
  if (token.rfind("quat:", 0) != 0) {
    return bad_operand(what, token, "expected 1, i, j, k, -1, -i, -j, -k or quat:w,x,y,z");
  }
  Expected<std::vector<double>> values = parse_number_list(token.substr(5), 4);
  if (!values) return bad_operand(what, token, values.error().message);
  return glm::dquat((*values)[0], (*values)[1], (*values)[2], (*values)[3]);
}

double quaternion_norm(const glm::dquat& q) {
  double largest = std::max({std::abs(q.w), std::abs(q.x), std::abs(q.y), std::abs(q.z)});
  if (largest == 0.0 || !std::isfinite(largest)) return largest;
  return largest * glm::length(q / largest);
}

Expected<glm::dquat> quaternion_inverse(const glm::dquat& q, const std::string& what) {
  double norm = quaternion_norm(q);
  if (norm == 0.0) return fail(ErrorKind::bad_input, what + " is the zero quaternion, which has no inverse");
  // q* / |q|^2 as (q* / |q|) / |q|: |q|^2 itself under- or overflows long before the inverse does.
  glm::dquat inverse = (glm::conjugate(q) / norm) / norm;
  if (!is_finite(inverse)) {
    return fail(ErrorKind::bad_input, what + " has norm " + short_number(norm) + ": its inverse overflows a double");
  }
  return inverse;
}

glm::dquat hamilton_product(const std::vector<glm::dquat>& factors) {
  glm::dquat product(1.0, 0.0, 0.0, 0.0);
  for (const glm::dquat& factor : factors) product = product * factor;
  return product;
}

Expected<glm::dquat> require_unit_quaternion(const glm::dquat& q, const std::string& what) {
  double norm = quaternion_norm(q);
  if (std::abs(norm - 1.0) <= kUnitNormTolerance) return q;
  return fail(ErrorKind::bad_input,
              what + " has norm " + short_number(norm) + ", not 1 within 1e-06: only a unit quaternion is a rotation");
}

const std::vector<QuaternionOperationInfo>& quaternion_operations() {
  static const std::vector<QuaternionOperationInfo> table = {
      {QuaternionOperation::conjugate, "conjugate", "Q", "q* = w - xi - yj - zk", 1, 1},
      {QuaternionOperation::norm, "norm", "Q", "|q| = sqrt(q q*) = sqrt(w^2 + x^2 + y^2 + z^2)", 1, 1},
      {QuaternionOperation::inverse, "inverse", "Q", "q^-1 = q* / |q|^2 (= q* for a unit q)", 1, 1},
      {QuaternionOperation::sum, "sum", "Q Q...", "q1 + q2 + ..., component by component", 2, -1},
      {QuaternionOperation::scale, "scale", "S Q", "s q = (s w, s x, s y, s z)", 2, 2},
      {QuaternionOperation::mul, "mul", "Q Q...", "q1 q2 ... qn, the Hamilton product, left to right", 1, -1},
  };
  return table;
}

const QuaternionOperationInfo* find_quaternion_operation(std::string_view name) {
  for (const QuaternionOperationInfo& info : quaternion_operations()) {
    if (name == info.name) return &info;
  }
  return nullptr;
}

Expected<QuaternionResult> evaluate_quaternion_operation(const QuaternionOperationInfo& info,
                                                         const std::vector<std::string>& operands) {
  const int count = static_cast<int>(operands.size());
  if (count < info.min_operands || (info.max_operands >= 0 && count > info.max_operands)) {
    return fail(ErrorKind::bad_input, std::string("'") + info.name + "' takes " + info.operands + ", got " +
                                          std::to_string(count) + " argument" + (count == 1 ? "" : "s"));
  }
  QuaternionResult result;
  size_t first_quaternion = 0;
  if (info.operation == QuaternionOperation::scale) {
    std::optional<double> s = parse_number(operands[0]);
    if (!s) return bad_operand("argument 1", operands[0], "the factor is not a finite number");
    result.scalar = *s;
    first_quaternion = 1;
  }
  for (size_t n = first_quaternion; n < operands.size(); ++n) {
    Expected<glm::dquat> q = parse_quaternion_factor(operands[n], "argument " + std::to_string(n + 1));
    if (!q) return fail(q.error());
    result.operands.push_back(*q);
  }
  const glm::dquat& q = result.operands.front();
  Expected<glm::dquat> value = q;
  switch (info.operation) {
    case QuaternionOperation::conjugate: value = glm::conjugate(q); break;
    case QuaternionOperation::norm:
      value = glm::dquat(quaternion_norm(q), 0.0, 0.0, 0.0);
      result.is_scalar = true;
      break;
    case QuaternionOperation::inverse: value = quaternion_inverse(q, "argument 1"); break;
    case QuaternionOperation::sum: {
      glm::dquat sum(0.0, 0.0, 0.0, 0.0);
      for (const glm::dquat& term : result.operands) sum = sum + term;
      value = sum;
      break;
    }
    case QuaternionOperation::scale: value = result.scalar * q; break;
    case QuaternionOperation::mul: {
      glm::dquat product(1.0, 0.0, 0.0, 0.0);
      for (const glm::dquat& factor : result.operands) {
        product = product * factor;
        result.partial_products.push_back(product);
        if (!is_finite(product)) break;
      }
      value = product;
      break;
    }
  }
  if (!value) return fail(value.error());
  Expected<glm::dquat> finite = finite_result(*value, info.name);
  if (!finite) return fail(finite.error());
  result.value = *finite;
  return result;
}

std::string unit_quaternion_token(const glm::dquat& q) {
  for (const NamedUnit& unit : kUnits) {
    if (q == unit.value) return unit.token;
  }
  return "";
}

}  // namespace qv
