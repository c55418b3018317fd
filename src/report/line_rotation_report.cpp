#include "report/line_rotation_report.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "math/axis_angle.h"
#include "math/degrees.h"
#include "math/quaternion.h"
#include "report/matrix_print.h"
#include "report/text_number.h"

namespace qv {

namespace {

constexpr double kRadToDeg = 180.0 / glm::pi<double>();

double max_abs_diff(const glm::dmat4& a, const glm::dmat4& b) {
  double d = 0.0;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  }
  return d;
}

}  // namespace

LineRotation compute_line_rotation(const glm::dvec3& point, const glm::dvec3& axis, double angle_deg) {
  LineRotation line;
  line.point = point;
  line.axis = axis;
  line.angle_deg = angle_deg;
  const double angle_rad = degrees_to_radians(angle_deg);
  line.steps = rotation_about_line_steps(point, axis, angle_rad);
  line.composite = rotation_about_line_composite(point, axis, angle_rad);
  line.quaternion = rotation_about_line_quaternion(point, axis, angle_rad);
  line.rodrigues = rotation_about_line_rodrigues(point, axis, angle_rad);
  line.basis = rotation_about_axis_basis_form(axis, angle_rad);
  const glm::dmat4 basis4 =
      glm::translate(glm::dmat4(1.0), point) * glm::dmat4(line.basis.matrix) * glm::translate(glm::dmat4(1.0), -point);
  line.max_difference = std::max({max_abs_diff(line.composite, line.quaternion),
                                  max_abs_diff(line.composite, line.rodrigues), max_abs_diff(line.composite, basis4)});
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) line.finite = line.finite && std::isfinite(line.composite[c][r]);
  }
  return line;
}

void write_line_rotation(JsonWriter& json, const LineRotation& line) {
  json.key("point").numbers(&line.point[0], 3);
  json.key("axis").numbers(&line.axis[0], 3);
  json.key("angle_deg").value(line.angle_deg);
  json.key("alpha_deg").value(line.steps.alpha_rad * kRadToDeg);
  json.key("beta_deg").value(line.steps.beta_rad * kRadToDeg);
  json.key("matrix");
  json_matrix(json, line.composite);
  json.key("composite").begin_object();
  json.key("formula").value("T2 Rz(alpha) Ry(-beta) Rx(theta) Ry(beta) Rz(-alpha) T1");
  json.key("steps").begin_array();
  for (int i = 0; i < 7; ++i) {
    json.begin_object();
    json.key("name").value(line.steps.names[i]);
    json.key("matrix");
    json_matrix(json, line.steps.steps[i]);
    json.end_object();
  }
  json.end_array();
  json.key("matrix");
  json_matrix(json, line.composite);
  json.end_object();
  json.key("quaternion").begin_object();
  json.key("formula").value("v -> p + q (v - p) q*");
  glm::dquat q = canonical(axis_angle_to_quat(line.axis, degrees_to_radians(line.angle_deg)));
  double quat[4] = {q.w, q.x, q.y, q.z};
  json.key("quat_wxyz").numbers(quat, 4);
  json.key("matrix");
  json_matrix(json, line.quaternion);
  json.end_object();
  json.key("rodrigues").begin_object();
  json.key("formula").value("T(p) (I + sin(theta) K + (1 - cos(theta)) K^2) T(-p)");
  json.key("matrix");
  json_matrix(json, line.rodrigues);
  json.end_object();
  json.key("basis_form").begin_object();
  json.key("formula").value(
      "M = B Rx(theta) B^T, B = (r, s, t): the unit axis r and two unit vectors at right angles "
      "to it and to each other (about the line through the point: T(p) M T(-p))");
  json.key("B");
  json_matrix(json, line.basis.basis);
  json.key("M");
  json_matrix(json, line.basis.matrix);
  json.end_object();
  json.key("max_difference").value(line.max_difference);
}

void print_line_rotation(std::ostream& out, const LineRotation& line) {
  out << "line         through " << format_text_number(line.point.x) << "," << format_text_number(line.point.y) << ","
      << format_text_number(line.point.z) << " along " << format_text_number(line.axis.x) << ","
      << format_text_number(line.axis.y) << "," << format_text_number(line.axis.z) << ", angle "
      << format_text_number(line.angle_deg) << " degrees\n";
  out << "alpha_deg    " << format_text_number(line.steps.alpha_rad * kRadToDeg) << "   (azimuth of the axis)\n";
  out << "beta_deg     " << format_text_number(line.steps.beta_rad * kRadToDeg) << "   (elevation of the axis)\n";
  out << "steps        in the order they act on a vertex (right to left in the product)\n";
  for (int i = 0; i < 7; ++i) {
    out << "  " << i + 1 << ". " << line.steps.names[i] << "\n";
    text_matrix(out, "             ", line.steps.steps[i]);
  }
  text_matrix(out, "composite    ", line.composite);
  out << "             T2 Rz(alpha) Ry(-beta) Rx(theta) Ry(beta) Rz(-alpha) T1\n";
  text_matrix(out, "B            ", line.basis.basis);
  out << "             columns r (the axis), s, t: an orthonormal basis\n";
  text_matrix(out, "B Rx B^T     ", line.basis.matrix);
  out << "             the same rotation through the basis (about the origin; T(p) M T(-p) about the line)\n";
  text_matrix(out, "quaternion   ", line.quaternion);
  out << "             v -> p + q (v - p) q*\n";
  out << "max_difference " << format_text_number(line.max_difference)
      << "   (composite vs quaternion, Rodrigues and B Rx B^T)\n";
}

}  // namespace qv
