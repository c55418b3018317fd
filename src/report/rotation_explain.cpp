#include "report/rotation_explain.h"

#include <cmath>
#include <string>

#include <glm/gtc/constants.hpp>

#include "math/axis_angle.h"
#include "math/quaternion.h"
#include "math/rotation_matrix.h"
#include "report/matrix_print.h"
#include "report/rotation_report.h"
#include "report/text_number.h"

namespace qv {

namespace {

constexpr double kRadToDeg = 180.0 / glm::pi<double>();

// The quaternion route (Shepperd's method, then atan2), an independent answer to compare with.
AxisAngle quaternion_route(const glm::dmat3& r) { return quat_to_axis_angle(matrix_to_quat(r)); }

const char* axis_note(const TraceDecomposition& d) {
  if (!d.axis_defined) return "R - I is zero: the identity turns about no axis";
  if (d.axis_from_skew) {
    return "below 90 degrees: from vec(R - R^T) = 2 sin(theta) n, which keeps the digits the adjugate "
           "(~ theta^2) loses";
  }
  return d.sign_from_skew ? "the adjugate column, its sign from vec(R - R^T) = 2 sin(theta) n"
                          : "the adjugate column; at 180 degrees both signs are the same rotation and the first "
                            "non-zero component is made positive";
}

// A unit axis, or null beside `key`_defined false where there is none.
void json_axis(JsonWriter& json, const std::string& key, const glm::dvec3& axis, bool defined) {
  if (defined) {
    json.key(key).numbers(&axis[0], 3);
  } else {
    json.key(key).null();
  }
  json.key(key + "_defined").value(defined);
}

}  // namespace

void write_trace_explanation(JsonWriter& json, const glm::dmat3& r) {
  TraceDecomposition d = decompose_rotation_matrix(r);
  json.key("trace").value(d.trace);
  json.key("cos_theta").value(d.cos_theta);
  json.key("sin_theta").value(d.sin_theta);
  json.key("angle_deg").value(d.angle_rad * kRadToDeg);
  json.key("acos_angle_deg").value(d.acos_angle_rad * kRadToDeg);
  json.key("r_minus_i");
  json_matrix(json, d.r_minus_i);
  json.key("adjugate");
  json_matrix(json, d.adjugate);
  json.key("adjugate_columns").begin_array();
  for (int c = 0; c < 3; ++c) json.numbers(&d.adjugate[c][0], 3);
  json.end_array();
  json.key("column").value(d.column);
  json_axis(json, "adjugate_axis", d.adjugate_axis, d.adjugate_axis_defined);
  json_axis(json, "skew_axis", d.skew_axis, d.skew_axis_defined);
  json_axis(json, "axis", d.axis, d.axis_defined);
  json.key("axis_from").value(d.axis_from_skew ? "skew" : "adjugate");
  json.key("axis_note").value(axis_note(d));
  AxisAngle q = quaternion_route(r);
  json.key("quaternion_route").begin_object();
  json.key("angle_deg").value(q.angle_rad * kRadToDeg);
  json_axis(json, "axis", q.axis, q.axis_defined);
  json.key("angle_difference_deg").value(std::abs(q.angle_rad - d.angle_rad) * kRadToDeg);
  json.end_object();
}

void print_trace_explanation(std::ostream& out, const glm::dmat3& r) {
  TraceDecomposition d = decompose_rotation_matrix(r);
  out << "decomposition  the lecture's route: trace -> angle, adj(R - I) -> axis\n";
  out << "trace        " << format_text_number(d.trace) << "   (= 1 + 2 cos theta)\n";
  out << "cos_theta    " << format_text_number(d.cos_theta) << "   ((trace - 1) / 2)\n";
  out << "sin_theta    " << format_text_number(d.sin_theta) << "   (|vec(R - R^T)| / 2)\n";
  out << "angle_deg    " << format_text_number(d.angle_rad * kRadToDeg)
      << "   (atan2(sin, cos); acos of the trace alone: " << format_text_number(d.acos_angle_rad * kRadToDeg) << ")\n";
  text_matrix(out, "R - I        ", d.r_minus_i);
  text_matrix(out, "adj(R - I)   ", d.adjugate);
  out << "             (= (2 - 2 cos theta) n n^T: every column is a multiple of the axis n)\n";
  for (int c = 0; c < 3; ++c) {
    out << "column " << c << "     " << text_vector(d.adjugate[c])
        << (c == d.column ? "   <- the largest diagonal entry" : "") << "\n";
  }
  out << "column axis  "
      << (d.adjugate_axis_defined
              ? text_vector(d.adjugate_axis) + "   (column " + std::to_string(d.column) + " normalised, signed)"
              : std::string("undefined   (adj(R - I) = 0: R - I has rank below 2)"))
      << "\n";
  out << "skew axis    "
      << (d.skew_axis_defined ? text_vector(d.skew_axis) + "   (vec(R - R^T) normalised)"
                              : std::string("undefined   (R - R^T = 0: sin theta = 0, the identity or 180 degrees)"))
      << "\n";
  out << "axis         " << (d.axis_defined ? text_vector(d.axis) : std::string("undefined")) << "   (" << axis_note(d)
      << ")\n";
  AxisAngle q = quaternion_route(r);
  out << "check        quaternion route: " << format_text_number(q.angle_rad * kRadToDeg) << " degrees about "
      << (q.axis_defined ? text_vector(q.axis) : std::string("no axis (the identity)")) << "\n";
}

void write_product_explanation(JsonWriter& json, const glm::dquat& a, const glm::dquat& b) {
  glm::dquat p = b * a, swapped = a * b;
  json.key("order").value("p = q_B q_A: A is applied first");
  json.key("q_a");
  json_quat(json, a);
  json.key("q_b");
  json_quat(json, b);
  json.key("product");
  json_quat(json, p);
  json.key("left_matrix");
  json_matrix(json, quat_left_matrix(b));
  json.key("right_matrix");
  json_matrix(json, quat_right_matrix(a));
  json.key("matrix_note").value("rows; columns act on (w, x, y, z): p = left_matrix q_A = right_matrix q_B");
  AxisAngle s = quat_to_axis_angle(swapped);
  json.key("swapped").begin_object();
  json.key("order").value("q_A q_B: B applied first");
  json.key("quat_wxyz");
  json_quat(json, swapped);
  json_axis(json, "axis", s.axis, s.axis_defined);
  json.key("angle_deg").value(s.angle_rad * kRadToDeg);
  json.end_object();
  json.key("angle_between_deg").value(angle_between(p, swapped) * kRadToDeg);
}

void print_product_explanation(std::ostream& out, const glm::dquat& a, const glm::dquat& b) {
  glm::dquat p = b * a, swapped = a * b;
  out << "product      p = q_B q_A (A applied first); quaternions (w, x, y, z), not canonicalised\n";
  out << "q_A          " << text_quat(a) << "\n";
  out << "q_B          " << text_quat(b) << "\n";
  out << "q_B q_A      " << text_quat(p) << "\n";
  text_matrix(out, "L(q_B)       ", quat_left_matrix(b));
  out << "             p = L(q_B) q_A, q_A as a column\n";
  text_matrix(out, "R(q_A)       ", quat_right_matrix(a));
  out << "             p = R(q_A) q_B, q_B as a column\n";
  AxisAngle s = quat_to_axis_angle(swapped);
  out << "q_A q_B      " << text_quat(swapped) << "   (swapped: B first; "
      << format_text_number(s.angle_rad * kRadToDeg) << " degrees about "
      << (s.axis_defined ? text_vector(s.axis) : std::string("no axis")) << ")\n";
  out << "difference   " << format_text_number(angle_between(p, swapped) * kRadToDeg)
      << " degrees between the rotations q_B q_A and q_A q_B (0 when they commute)\n";
}

}  // namespace qv
