#include "math/rotation_spec.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "math/axis_angle.h"
#include "math/degrees.h"
#include "math/euler.h"
#include "math/named_euler.h"
#include "math/quaternion.h"
#include "math/rotation_matrix.h"
#include "text/printable.h"

namespace qv {

std::optional<double> parse_number(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

Expected<std::vector<double>> parse_number_list(std::string_view text, int count) {
  std::vector<double> values;
  size_t start = 0;
  while (true) {
    size_t comma = text.find(',', start);
    std::string_view item =
        text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    std::optional<double> value = parse_number(item);
    if (!value) return fail(ErrorKind::bad_input, "\"" + std::string(item) + "\" is not a finite number");
    values.push_back(*value);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (count >= 0 && static_cast<int>(values.size()) != count) {
    return fail(ErrorKind::bad_input,
                "expected " + std::to_string(count) + " comma-separated numbers, got " + std::to_string(values.size()));
  }
  return values;
}

namespace {

// The spec and the reason may echo user input: control characters escaped, long text cut with "…".
tl::unexpected<Error> bad_rotation(std::string_view spec, const std::string& why) {
  return fail(ErrorKind::bad_input, "bad rotation \"" + printable(spec, 80) + "\": " + printable(why, 160));
}

// Quaternions whose norm lies outside [1e-150, 1e150] are refused by name: their squared norm is not a
// normal double (it underflows below ~1.5e-154 and overflows above ~1.3e154), so nothing downstream
// computes with them reliably. The norm itself is computed scaled, so it is right even there.
constexpr double kMinQuatNorm = 1e-150;
constexpr double kMaxQuatNorm = 1e150;

double scaled_norm(const glm::dquat& q) {
  const double m = std::max(std::max(std::abs(q.w), std::abs(q.x)), std::max(std::abs(q.y), std::abs(q.z)));
  if (m == 0.0) return 0.0;
  const glm::dquat s(q.w / m, q.x / m, q.y / m, q.z / m);
  return m * std::sqrt(glm::dot(s, s));  // inf when the norm exceeds DBL_MAX
}

std::string norm_text(double norm) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", norm);
  return buf;
}

Expected<ParsedRotation> ok(const glm::dquat& q) {
  if (!is_finite(q)) return fail(ErrorKind::bad_input, "the rotation is out of range (a value overflowed)");
  return ParsedRotation{q, std::nullopt, std::nullopt};
}

Expected<ParsedRotation> from_matrix(std::string_view spec, const glm::dmat3& m) {
  RotationCheck check = check_rotation(m);
  if (!check.ok) return bad_rotation(spec, check.error);
  std::optional<glm::dmat3> clean = nearest_rotation(m);
  if (!clean) return bad_rotation(spec, "the matrix is singular");
  Expected<ParsedRotation> result = ok(matrix_to_quat(*clean));
  if (result) result->typed_matrix = m;
  return result;
}

Expected<ParsedRotation> typed_euler(const TypedEuler& typed) {
  Expected<ParsedRotation> result = ok(euler_degrees_to_quat(typed.angles_deg, typed.convention));
  if (result) result->typed_euler = typed;
  return result;
}

}  // namespace

Expected<ParsedRotation> parse_rotation_spec(std::string_view spec) {
  size_t colon = spec.find(':');
  if (colon == std::string_view::npos) {
    return bad_rotation(spec,
                        "expected KIND:VALUES with KIND one of quat, axis, rotvec, euler, rpy, ypr, matrix, basis");
  }
  std::string_view kind = spec.substr(0, colon);
  std::string_view rest = spec.substr(colon + 1);
  // The first error of a number list, in the rotation's sentence after `lead`.
  const auto bad_numbers = [&](const std::string& lead, const Error& error) {
    return bad_rotation(spec, lead + error.message);
  };

  if (kind == "quat") {
    auto v = parse_number_list(rest, 4);
    if (!v) return bad_numbers("", v.error());
    glm::dquat q((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
    // Keep a quaternion that is already unit to rounding bit for bit, so printed output parses back exactly.
    double norm_sq = glm::dot(q, q);
    if (std::abs(norm_sq - 1.0) <= 4.0 * 2.220446049250313e-16) return ok(q);
    const double norm = scaled_norm(q);
    if (norm == 0.0) return bad_rotation(spec, "a zero quaternion is not a rotation");
    if (norm < kMinQuatNorm)
      return bad_rotation(spec, "norm " + norm_text(norm) + " is too small to normalise (at least 1e-150)");
    if (!(norm <= kMaxQuatNorm)) {
      return bad_rotation(spec, "norm " + (std::isfinite(norm) ? norm_text(norm) : std::string("above 1.8e308")) +
                                    " is too large to normalise (at most 1e150)");
    }
    std::optional<glm::dquat> unit = try_normalize(q);
    if (!unit) return bad_rotation(spec, "a zero quaternion is not a rotation");
    return ok(*unit);
  }
  if (kind == "axis") {
    size_t second = rest.rfind(':');
    if (second == std::string_view::npos) return bad_rotation(spec, "expected axis:x,y,z:DEG");
    auto axis = parse_number_list(rest.substr(0, second), 3);
    if (!axis) return bad_numbers("axis: ", axis.error());
    std::optional<double> angle_deg = parse_number(rest.substr(second + 1));
    if (!angle_deg) return bad_rotation(spec, "the angle is not a finite number of degrees");
    std::optional<glm::dvec3> unit = try_unit_vector(glm::dvec3((*axis)[0], (*axis)[1], (*axis)[2]));
    if (!unit) return bad_rotation(spec, "the axis has zero length");
    return ok(axis_angle_to_quat(*unit, degrees_to_radians(*angle_deg)));
  }
  if (kind == "rotvec") {
    auto v = parse_number_list(rest, 3);
    if (!v) return bad_numbers("", v.error());
    glm::dvec3 r((*v)[0], (*v)[1], (*v)[2]);
    if (!std::isfinite(glm::length(r))) return bad_rotation(spec, "the rotation vector is too long");
    return ok(rotvec_to_quat(r));
  }
  if (kind == "euler") {
    size_t second = rest.find(':');
    if (second == std::string_view::npos) return bad_rotation(spec, "expected euler:SEQ:a,b,c");
    std::string_view sequence = rest.substr(0, second);
    std::optional<EulerConvention> convention = parse_euler_convention(sequence);
    if (!convention) {
      return bad_rotation(spec,
                          "unknown Euler sequence \"" + std::string(sequence) +
                              "\" (three of X, Y, Z, neighbours different; uppercase intrinsic, lowercase extrinsic)");
    }
    auto v = parse_number_list(rest.substr(second + 1), 3);
    if (!v) return bad_numbers("angles: ", v.error());
    return typed_euler(TypedEuler{*convention, glm::dvec3((*v)[0], (*v)[1], (*v)[2])});
  }
  if (const NamedEulerConvention* named = find_named_euler_convention(kind)) {
    auto v = parse_number_list(rest, 3);
    if (!v) {
      return bad_numbers(std::string("expected ") + named->key + ":" + named->angle_names[0] + "," +
                             named->angle_names[1] + "," + named->angle_names[2] + " in degrees: ",
                         v.error());
    }
    return typed_euler(TypedEuler{named->convention, glm::dvec3((*v)[0], (*v)[1], (*v)[2])});
  }
  if (kind == "matrix") {
    auto v = parse_number_list(rest, 9);
    if (!v) return bad_numbers("", v.error());
    glm::dmat3 m;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[c][r] = (*v)[3 * r + c];  // row-major text, column-major GLM
    }
    return from_matrix(spec, m);
  }
  if (kind == "basis") {
    glm::dvec3 columns[3];
    size_t start = 0;
    for (int i = 0; i < 3; ++i) {
      size_t semicolon = rest.find(';', start);
      if ((i < 2) != (semicolon != std::string_view::npos)) {
        return bad_rotation(spec, "expected three vectors u;v;w separated by ';'");
      }
      auto v = parse_number_list(rest.substr(start, i < 2 ? semicolon - start : std::string_view::npos), 3);
      if (!v) return bad_numbers(std::string(1, "uvw"[i]) + ": ", v.error());
      columns[i] = glm::dvec3((*v)[0], (*v)[1], (*v)[2]);
      start = semicolon + 1;
    }
    return from_matrix(spec, matrix_from_basis(columns[0], columns[1], columns[2]));
  }
  return bad_rotation(
      spec, "unknown kind \"" + std::string(kind) + "\" (quat, axis, rotvec, euler, rpy, ypr, matrix, basis)");
}

std::string format_quat_spec(const glm::dquat& q) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "quat:%.17g,%.17g,%.17g,%.17g", q.w, q.x, q.y, q.z);
  return buf;
}

}  // namespace qv
