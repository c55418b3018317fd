#include "ui/orientation_input.h"

#include <cmath>
#include <cstdio>

#include "math/axis_angle.h"
#include "math/quaternion.h"
#include "math/rotation_matrix.h"
#include "math/rotation_spec.h"
#include "ui/number_format.h"

namespace qv {
namespace {

constexpr double kRadToDeg = 57.295779513082320876798;
constexpr const char* kUndefinedAxis = "undefined";

// Writes into `out`, reusing its storage: the panel reformats its fields every frame of a drag.
void join(const double* values, const NumberKind* kinds, int count, std::string& out) {
  out.clear();
  for (int i = 0; i < count; ++i) {
    if (i) out += ", ";
    append_number(out, values[i], kinds[i]);
  }
}

void join(const double* values, int count, NumberKind kind, std::string& out) {
  NumberKind kinds[9];
  for (int i = 0; i < count && i < 9; ++i) kinds[i] = kind;
  join(values, kinds, count, out);
}

// The spec parser names itself ("bad rotation \"quat:...\": why"); the panel's field already says which
// form it is, so keep only the reason.
std::string reason_of(const std::string& error) {
  std::size_t colon = error.find("\": ");
  return colon == std::string::npos ? error : error.substr(colon + 3);
}

}  // namespace

Expected<glm::dquat> parse_orientation_input(OrientationField field, std::string_view text,
                                             const EulerConvention& convention) {
  std::string spec;
  switch (field) {
    case OrientationField::quaternion: spec = "quat:" + std::string(text); break;
    case OrientationField::rotation_vector: spec = "rotvec:" + std::string(text); break;
    case OrientationField::matrix: spec = "matrix:" + std::string(text); break;
    case OrientationField::euler: spec = "euler:" + convention.name() + ":" + std::string(text); break;
    case OrientationField::spec: spec = std::string(text); break;
    case OrientationField::axis_angle: {
      // "x, y, z, DEG" is easier to type than the spec's "x,y,z:DEG"; the last comma becomes the colon.
      std::size_t last = text.rfind(',');
      if (last == std::string_view::npos)
        return fail(ErrorKind::bad_input, "expected 4 comma-separated numbers (axis x, y, z and the angle in degrees)");
      // The identity's text given back ("undefined, 0"): no axis, so only a whole number of turns.
      if (text.substr(0, last).find(kUndefinedAxis) != std::string_view::npos) {
        const std::optional<double> deg = parse_number(text.substr(last + 1));
        if (deg && std::isfinite(*deg) && std::fmod(*deg, 360.0) == 0.0) return glm::dquat(1.0, 0.0, 0.0, 0.0);
        return fail(ErrorKind::bad_input, "an angle other than 0 needs an axis");
      }
      spec = "axis:" + std::string(text.substr(0, last)) + ":" + std::string(text.substr(last + 1));
      break;
    }
  }
  Expected<ParsedRotation> parsed = parse_rotation_spec(spec);
  if (!parsed)
    return fail(ErrorKind::bad_input,
                field == OrientationField::spec ? parsed.error().message : reason_of(parsed.error().message));
  return parsed->rotation;
}

void format_orientation_field(OrientationField field, const glm::dquat& q_in, const EulerConvention& convention,
                              std::string& out) {
  glm::dquat q = canonical(normalize_or_identity(q_in));
  switch (field) {
    case OrientationField::quaternion: {
      double v[4] = {q.w, q.x, q.y, q.z};
      return join(v, 4, NumberKind::unit, out);
    }
    case OrientationField::axis_angle: {
      AxisAngle aa = quat_to_axis_angle(q);
      if (!aa.axis_defined) {  // the identity: every axis is as good as any, so none is shown
        out = kUndefinedAxis;
        out += ", ";
        append_number(out, 0.0, NumberKind::degrees);
        return;
      }
      double v[4] = {aa.axis.x, aa.axis.y, aa.axis.z, aa.angle_rad * kRadToDeg};
      const NumberKind kinds[4] = {NumberKind::unit, NumberKind::unit, NumberKind::unit, NumberKind::degrees};
      return join(v, kinds, 4, out);
    }
    case OrientationField::rotation_vector: {
      glm::dvec3 r = quat_to_rotvec(q);
      double v[3] = {r.x, r.y, r.z};
      return join(v, 3, NumberKind::radians, out);
    }
    case OrientationField::matrix: {
      glm::dmat3 m = quat_to_matrix(q);
      double v[9];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) v[3 * r + c] = m[c][r];  // GLM is column-major: m[c][r]
      return join(v, 9, NumberKind::matrix_entry, out);      // the spec accepts a matrix 1e-6 from orthogonal
    }
    case OrientationField::euler: {
      EulerAngles e = quat_to_euler(q, convention);
      double v[3] = {e.angles_rad.x * kRadToDeg, e.angles_rad.y * kRadToDeg, e.angles_rad.z * kRadToDeg};
      return join(v, 3, NumberKind::degrees, out);
    }
    case OrientationField::spec: {
      // Into `out`'s own storage: a panel that shows it every frame allocates nothing.
      const glm::dquat c = canonical(normalize_or_identity(q));
      char buf[128];
      std::snprintf(buf, sizeof buf, "quat:%.17g,%.17g,%.17g,%.17g", c.w, c.x, c.y, c.z);
      out.assign(buf);
      return;
    }
  }
  out.clear();
}

std::string format_orientation_field(OrientationField field, const glm::dquat& q, const EulerConvention& convention) {
  std::string out;
  format_orientation_field(field, q, convention, out);
  return out;
}

std::string orientation_spec(const glm::dquat& q) { return format_quat_spec(canonical(normalize_or_identity(q))); }

}  // namespace qv
