#include "report/rotation_report.h"

#include <cmath>
#include <cstdio>
#include <string>

#include <glm/gtc/constants.hpp>
#include <glm/matrix.hpp>

#include "math/axis_angle.h"
#include "math/euler.h"
#include "math/named_euler.h"
#include "math/quaternion.h"
#include "math/rotation_matrix.h"
#include "report/text_number.h"

namespace qv {

namespace {

constexpr double kRadToDeg = 180.0 / glm::pi<double>();

// Everything the report prints, computed once from the unit quaternion.
struct Representations {
  glm::dquat q;
  AxisAngle axis_angle;
  glm::dvec3 rotvec;
  glm::dmat3 matrix;
  RotationCheck check;
};

Representations compute(const glm::dquat& input) {
  Representations r;
  r.q = canonical(normalize_or_identity(input));
  r.axis_angle = quat_to_axis_angle(r.q);
  r.rotvec = quat_to_rotvec(r.q);
  r.matrix = quat_to_matrix(r.q);
  r.check = check_rotation(r.matrix);
  return r;
}

glm::dvec3 euler_deg(const EulerAngles& e) { return e.angles_rad * kRadToDeg; }

std::string join(const double* values, int count, const char* separator = "  ") {
  std::string out;
  for (int i = 0; i < count; ++i) {
    if (i) out += separator;
    out += format_text_number(values[i]);
  }
  return out;
}

}  // namespace

void write_rotation_report(JsonWriter& json, const glm::dquat& input) {
  Representations r = compute(input);
  double quat[4] = {r.q.w, r.q.x, r.q.y, r.q.z};
  json.key("quat_wxyz").numbers(quat, 4);
  if (r.axis_angle.axis_defined) {
    json.key("axis").numbers(&r.axis_angle.axis[0], 3);
  } else {
    json.key("axis").null();
  }
  json.key("axis_defined").value(r.axis_angle.axis_defined);
  json.key("angle_deg").value(r.axis_angle.angle_rad * kRadToDeg);
  json.key("rotvec").numbers(&r.rotvec[0], 3);
  json.key("matrix").begin_array();
  for (int row = 0; row < 3; ++row) {
    double values[3] = {r.matrix[0][row], r.matrix[1][row], r.matrix[2][row]};
    json.numbers(values, 3);
  }
  json.end_array();
  json.key("euler").begin_object();
  std::vector<bool> locks;
  for (const EulerConvention& c : all_euler_conventions()) {
    EulerAngles e = quat_to_euler(r.q, c);
    glm::dvec3 deg = euler_deg(e);
    json.key(c.name()).numbers(&deg[0], 3);
    locks.push_back(e.gimbal_lock);
  }
  json.end_object();
  json.key("gimbal_lock").begin_object();
  for (size_t i = 0; i < locks.size(); ++i) json.key(all_euler_conventions()[i].name()).value(bool(locks[i]));
  json.end_object();
  json.key("gimbal_margin_deg").begin_object();
  for (const EulerConvention& c : all_euler_conventions()) {
    json.key(c.name()).value(gimbal_margin_rad(quat_to_euler(r.q, c).angles_rad[1], c) * kRadToDeg);
  }
  json.end_object();
  for (const NamedEulerConvention& named : named_euler_conventions()) {
    EulerAngles e = quat_to_euler(r.q, named.convention);
    json.key(named.key).begin_object();
    for (int i = 0; i < 3; ++i) json.key(named.angle_names[i]).value(e.angles_rad[i] * kRadToDeg);
    json.key("convention").value(named.convention.name());
    json.key("formula").value(named.formula);
    json.key("gimbal_lock").value(e.gimbal_lock);
    json.key("gimbal_margin_deg").value(gimbal_margin_rad(e.angles_rad[1], named.convention) * kRadToDeg);
    json.end_object();
  }
  json.key("checks").begin_object();
  json.key("quat_norm").value(std::sqrt(glm::dot(r.q, r.q)));
  json.key("orthogonality_error").value(r.check.frobenius_error);
  json.key("det").value(r.check.det);
  json.end_object();
}

namespace {

const char* kTypedNote =
    "typed as -q of quat_wxyz: q and -q are the same rotation; the unit quaternions cover the rotations twice";

}  // namespace

void write_typed_quaternion(JsonWriter& json, const glm::dquat& typed) {
  double quat[4] = {typed.w, typed.x, typed.y, typed.z};
  json.key("typed_quat_wxyz").numbers(quat, 4);
  json.key("typed_note").value(kTypedNote);
}

void print_typed_quaternion(std::ostream& out, const glm::dquat& typed) {
  double quat[4] = {typed.w, typed.x, typed.y, typed.z};
  out << "typed        " << join(quat, 4) << "   (" << kTypedNote << ")\n";
}

void write_rotation_table(std::ostream& out, const glm::dquat& input) {
  Representations r = compute(input);
  double quat[4] = {r.q.w, r.q.x, r.q.y, r.q.z};
  out << "quat_wxyz    " << join(quat, 4) << "\n";
  out << "axis         "
      << (r.axis_angle.axis_defined ? join(&r.axis_angle.axis[0], 3) : "undefined   (the identity turns about no axis)")
      << "\n";
  out << "angle_deg    " << format_text_number(r.axis_angle.angle_rad * kRadToDeg) << "\n";
  out << "rotvec       " << join(&r.rotvec[0], 3) << "   (radians)\n";
  for (int row = 0; row < 3; ++row) {
    double values[3] = {r.matrix[0][row], r.matrix[1][row], r.matrix[2][row]};
    out << (row == 0 ? "matrix       " : "             ") << join(values, 3) << "\n";
  }
  for (const NamedEulerConvention& named : named_euler_conventions()) {
    EulerAngles e = quat_to_euler(r.q, named.convention);
    out << named.key << std::string(13 - std::string(named.key).size(), ' ');
    for (int i = 0; i < 3; ++i) {
      out << (i ? "  " : "") << named.angle_names[i] << " " << format_text_number(e.angles_rad[i] * kRadToDeg);
    }
    out << "   (" << named.formula << " = " << named.convention.name() << "; gimbal margin "
        << format_text_number(gimbal_margin_rad(e.angles_rad[1], named.convention) * kRadToDeg) << " deg"
        << (e.gimbal_lock ? ", gimbal lock" : "") << ")\n";
  }
  out << "euler        degrees; uppercase intrinsic, lowercase extrinsic; * gimbal lock (third angle set to 0);\n"
      << "             last column: gimbal margin, degrees from the middle angle to its singular value\n";
  for (const EulerConvention& c : all_euler_conventions()) {
    EulerAngles e = quat_to_euler(r.q, c);
    glm::dvec3 deg = euler_deg(e);
    out << "  " << c.name() << (e.gimbal_lock ? " *  " : "    ") << join(&deg[0], 3) << "   margin "
        << format_text_number(gimbal_margin_rad(e.angles_rad[1], c) * kRadToDeg) << "\n";
  }
  out << "checks       |q| = " << format_text_number(std::sqrt(glm::dot(r.q, r.q)))
      << "   ||R R^T - I|| = " << format_text_number(r.check.frobenius_error)
      << "   det R = " << format_text_number(r.check.det) << "\n";
}

}  // namespace qv
