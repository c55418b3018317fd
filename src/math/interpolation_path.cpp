#include "math/interpolation_path.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

#include "math/degrees.h"
#include "math/quaternion.h"

namespace qv {

namespace {

constexpr double kRadToDeg = 180.0 / glm::pi<double>();

bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

Expected<InterpolationPath> sample_interpolation(const PathRequest& request) {
  InterpolationPath path;
  path.from = normalize_or_identity(request.from.rotation);
  path.to = normalize_or_identity(request.to.rotation);
  path.angle_rad = angle_between(path.from, path.to);
  path.dot = glm::dot(path.from, path.to);
  const SlerpArc arc = request.method == PathMethod::slerp ? request.arc : SlerpArc::shortest;
  Expected<SlerpPlan> plan = plan_slerp(path.from, path.to, arc);
  if (!plan) return fail(plan.error());
  path.arc = *plan;

  OrientationCurve curve;
  const glm::dquat from = path.from, to = path.to;
  switch (request.method) {
    case PathMethod::euler: {
      const EulerConvention convention = request.convention.value_or(EulerConvention{});
      const auto& a = request.from.typed_euler;
      const auto& b = request.to.typed_euler;
      // Triples typed in this very convention are lerped as typed (0 -> 720 is two turns); anything else is
      // lerped as extracted, in the ranges quat_to_euler prints (170 -> -170 goes the long way).
      path.euler_typed = a && b && a->convention == convention && b->convention == convention;
      if (path.euler_typed) {
        path.euler_from_deg = a->angles_deg;
        path.euler_to_deg = b->angles_deg;
      } else {
        path.euler_from_deg = quat_to_euler(from, convention).angles_rad * kRadToDeg;
        path.euler_to_deg = quat_to_euler(to, convention).angles_rad * kRadToDeg;
      }
      const glm::dvec3 e0 = path.euler_from_deg, delta = path.euler_to_deg - path.euler_from_deg;
      if (!finite3(delta)) {
        return fail(ErrorKind::bad_input,
                    "the typed Euler angles of FROM and TO differ by more than a double holds, so no angle between "
                    "them can be lerped; reduce them first");
      }
      curve = [convention, e0, delta](double t) {
        return std::optional<glm::dquat>(euler_degrees_to_quat(e0 + t * delta, convention));
      };
      break;
    }
    case PathMethod::matrix: curve = [from, to](double t) { return matrix_lerp_projected(from, to, t); }; break;
    case PathMethod::nlerp:
      curve = [from, to](double t) { return std::optional<glm::dquat>(nlerp(from, to, t)); };
      break;
    case PathMethod::slerp: {
      const SlerpPlan chosen = path.arc;
      curve = [chosen](double t) { return std::optional<glm::dquat>(slerp_along(chosen, t)); };
      break;
    }
    case PathMethod::bezier: {
      const glm::dquat b = request.controls[0], c = request.controls[1];
      curve = [from, b, c, to](double t) { return std::optional<glm::dquat>(bezier(from, b, c, to, t)); };
      break;
    }
  }
  path.samples = sample_orientation_path(curve, from, request.steps);

  const glm::dmat3 m_from = quat_to_matrix(from), m_to = quat_to_matrix(to);
  for (const OrientationSample& s : path.samples) {
    PathSampleDetail d;
    switch (request.method) {
      case PathMethod::euler: {
        const EulerConvention convention = request.convention.value_or(EulerConvention{});
        d.euler_deg = path.euler_from_deg + s.t * (path.euler_to_deg - path.euler_from_deg);
        d.gimbal_margin_deg = gimbal_margin_rad(degrees_to_radians(d.euler_deg[1]), convention) * kRadToDeg;
        break;
      }
      case PathMethod::matrix:
        d.raw_matrix = matrix_lerp_raw(m_from, m_to, s.t);
        d.raw_check = check_rotation(d.raw_matrix);
        break;
      case PathMethod::nlerp: d.lerp_length = glm::length((1.0 - s.t) * path.arc.from + s.t * path.arc.to); break;
      case PathMethod::slerp: d.slerp_weights = slerp_weights(path.arc.theta_rad, s.t); break;
      case PathMethod::bezier: break;
    }
    path.details.push_back(d);
  }
  return path;
}

}  // namespace qv
