#include "report/sandwich_report.h"

#include <cmath>
#include <string>

#include <glm/gtc/constants.hpp>

#include "math/quaternion.h"
#include "report/matrix_print.h"
#include "report/text_number.h"

namespace qv {

namespace {

constexpr double kRadToDeg = 180.0 / glm::pi<double>();

const char* kFormula = "v' = q (0, v) q*: v as the pure quaternion (0, v), then two Hamilton products";
const char* kSplitFormula = "v' = m + sin(phi) r x v + cos(phi) (-r x (r x v)), m = v + r x (r x v)";

void json_quat(JsonWriter& json, const char* key, const glm::dquat& q) {
  json.key(key);
  json_quat(json, q);
}

void json_vector_or_null(JsonWriter& json, const char* key, const glm::dvec3& v, bool defined) {
  if (defined) {
    json.key(key).numbers(&v[0], 3);
  } else {
    json.key(key).null();
  }
}

std::string text_vector_or_undefined(const glm::dvec3& v, bool defined) {
  return defined ? text_vector(v) : std::string("undefined");
}

}  // namespace

bool sandwich_is_finite(const QuaternionSandwich& s) {
  for (const glm::dquat& q : {s.q, s.pure, s.left, s.result}) {
    if (!is_finite(q)) return false;
  }
  for (const glm::dvec3& v : {s.along, s.r_cross_v, s.across, s.sin_term, s.cos_term, s.split_sum}) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) return false;
  }
  return true;
}

void write_sandwich_explanation(JsonWriter& json, const QuaternionSandwich& s) {
  json.key("formula").value(kFormula);
  json_quat(json, "q", s.q);
  json.key("angle_deg").value(s.angle_rad * kRadToDeg);
  json_vector_or_null(json, "axis", s.axis, s.axis_defined);
  json.key("axis_defined").value(s.axis_defined);
  json_quat(json, "pure", s.pure);
  json_quat(json, "q_pure", s.left);
  json_quat(json, "q_pure_q_conj", s.result);
  json.key("scalar_part").value(s.result.w);
  json.key("split").begin_object();
  json.key("formula").value(kSplitFormula);
  json_vector_or_null(json, "m", s.along, s.axis_defined);
  json_vector_or_null(json, "r_cross_v", s.r_cross_v, s.axis_defined);
  json_vector_or_null(json, "across", s.across, s.axis_defined);
  json_vector_or_null(json, "sin_term", s.sin_term, s.axis_defined);
  json_vector_or_null(json, "cos_term", s.cos_term, s.axis_defined);
  json.key("sum").numbers(&s.split_sum[0], 3);
  json.end_object();
}

void print_sandwich_explanation(std::ostream& out, const QuaternionSandwich& s) {
  const bool d = s.axis_defined;
  out << "explain      " << kFormula << "\n";
  out << "q            " << text_quat(s.q)
      << "   ((cos(phi/2), sin(phi/2) r): phi = " << format_text_number(s.angle_rad * kRadToDeg)
      << " degrees about r = " << text_vector_or_undefined(s.axis, d) << ")\n";
  out << "(0, v)       " << text_quat(s.pure) << "   (the pure quaternion of v)\n";
  out << "q (0, v)     " << text_quat(s.left) << "\n";
  out << "q (0, v) q*  " << text_quat(s.result) << "   (scalar part " << format_text_number(s.result.w)
      << ": a pure quaternion again, (0, v'))\n";
  out << "split        " << kSplitFormula << "\n";
  out << "  m                  " << text_vector_or_undefined(s.along, d) << "   (v's part along r, unchanged)\n";
  out << "  r x v              " << text_vector_or_undefined(s.r_cross_v, d) << "\n";
  out << "  -r x (r x v)       " << text_vector_or_undefined(s.across, d) << "   (= v - m, v's part across r)\n";
  out << "  sin(phi) r x v     " << text_vector_or_undefined(s.sin_term, d) << "\n";
  out << "  cos(phi) (v - m)   " << text_vector_or_undefined(s.cos_term, d) << "\n";
  out << "  v'                 " << text_vector(s.split_sum)
      << (d ? "   (m + the two terms: the vector part of q (0, v) q*)" : "   (the identity: v' = v, no axis)") << "\n";
}

}  // namespace qv
