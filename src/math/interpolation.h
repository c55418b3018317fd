// interpolation.h: ways to go from one orientation to another over t in [0, 1], side by side, and the
// angular speed that tells them apart (Shoemake, "Animating rotation with quaternion curves", SIGGRAPH
// 1985): slerp turns at a constant rate about one axis; nlerp and matrix lerp follow the same great arc but
// slow at the ends and rush in the middle; Euler-angle lerp follows a different path that depends on the
// convention. Every function is per t so that a UI can animate it. Unit quaternions in, unit out; angles
// in radians; t outside [0, 1] extrapolates.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "error/error.h"
#include "math/euler.h"

namespace qv {

// Lerp of the Euler angles of a and b (as quat_to_euler extracts them, so in the printed ranges; no
// unwrapping, which is part of the lesson: 170 -> -170 goes the long way round).
glm::dquat euler_lerp(const glm::dquat& a, const glm::dquat& b, const EulerConvention& convention, double t);
// The same on given angle triples (radians).
glm::dquat euler_lerp(const glm::dvec3& a_rad, const glm::dvec3& b_rad, const EulerConvention& convention, double t);

// Entry-wise (1 - t) A + t B: not a rotation in between (it shrinks; at 180 degrees apart it is singular
// at t = 1/2). check_rotation tells by how much.
glm::dmat3 matrix_lerp_raw(const glm::dmat3& a, const glm::dmat3& b, double t);
// matrix_lerp_raw projected back to the nearest rotation; nothing where the raw matrix is singular. A matrix
// does not know q from -q: the sign returned is the one nearer to nlerp(a, b, t) (the projection lies on
// the same great arc), so successive t give a path without sign jumps that starts at a.
std::optional<glm::dquat> matrix_lerp_projected(const glm::dquat& a, const glm::dquat& b, double t);

// Normalised lerp along the shorter arc (b is negated when dot(a, b) < 0). With a and b in one
// hemisphere the chord stays at least 1/sqrt 2 from the origin, so the normalisation never divides by 0.
glm::dquat nlerp(const glm::dquat& a, const glm::dquat& b, double t);
glm::quat nlerp(const glm::quat& a, const glm::quat& b, float t);

// Spherical linear interpolation along the shorter arc (glm::slerp, which negates b when dot < 0 and falls
// back to lerp when the inputs are within 1 ulp of equal), renormalised.
glm::dquat slerp(const glm::dquat& a, const glm::dquat& b, double t);
glm::quat slerp(const glm::quat& a, const glm::quat& b, float t);

// --- The double cover: which arc slerp takes ---
// q and -q are the same rotation, so two great arcs on the unit sphere S3 join two orientations: the short
// one (S3 angle theta <= 90 degrees, a turn of at most 180) and the long one (the rest of the circle). slerp
// proper takes the short one (negating q2 when q1 . q2 < 0); the lecture's formula as written,
//   slerp(t; q1, q2) = sin((1 - t) theta) / sin(theta) q1 + sin(t theta) / sin(theta) q2, cos(theta) = q1 . q2,
// takes the literal arc to q2 as given, which is the long way exactly when q1 . q2 < 0.
enum class SlerpArc { shortest, literal };

struct SlerpPlan {
  glm::dquat from{1.0, 0.0, 0.0, 0.0};  // q1 as given (unit)
  glm::dquat to{1.0, 0.0, 0.0, 0.0};    // q2 as given, or -q2 when the shortest arc needed the flip
  double dot = 1.0;                     // q1 . q2 as given
  double theta_rad = 0.0;               // the S3 angle from `from` to `to`, in [0, pi]: half the angle turned
  bool negated = false;                 // to = -q2
  bool long_way = false;                // theta > pi/2: the turn is more than 180 degrees
};

// The arc from unit q1 to unit q2. theta is 2 atan2(|q1 - to|, |q1 + to|), exact where acos(q1 . q2) loses
// digits (near 0 and pi). Error (bad_input) for the literal arc between q and -q exactly: every great
// circle through both is the "long way", so none is defined.
Expected<SlerpPlan> plan_slerp(const glm::dquat& q1, const glm::dquat& q2, SlerpArc arc);

// The lecture's two weights at t for an S3 angle theta: sin((1 - t) theta) / sin theta and
// sin(t theta) / sin theta; (1 - t, t), their limit, when sin theta is 0 (theta = 0).
struct SlerpWeights {
  double from = 1.0;
  double to = 0.0;
};
SlerpWeights slerp_weights(double theta_rad, double t);

// weights.from * plan.from + weights.to * plan.to, renormalised (a unit quaternion on the planned arc).
glm::dquat slerp_along(const SlerpPlan& plan, double t);

// --- Samples along a path ---
// An orientation path as the command line and the panels sample it: the curve gives the quaternion at t,
// or nothing where the method has none (the matrix lerp's singular midpoint).
using OrientationCurve = std::function<std::optional<glm::dquat>(double)>;

struct OrientationSample {
  double t = 0.0;
  std::optional<glm::dquat> q;        // as the curve gives it: no sign chosen per sample, so q(t) is continuous
  double angle_from_start_rad = 0.0;  // angle_between(start, q)
  std::optional<double> speed_rad;    // radians per unit t (central difference over +-h, one-sided at 0 and 1)
};

// steps + 1 samples at t = 0, 1/steps, ..., 1 (steps >= 1). The quaternions keep the sign the curve gives
// (the double cover stays visible: a slerp that ends at -q2 prints -q2); angles compare rotations.
std::vector<OrientationSample> sample_orientation_path(const OrientationCurve& curve, const glm::dquat& start,
                                                       int steps, double h = 1e-6);

// Cubic Bezier over orientations by De Casteljau's construction with slerp (Shoemake 1985): passes
// through q0 at t = 0 and q3 at t = 1; the angular velocity at t = 0 is 3 * log(q0^-1 q1) (body frame),
// the analogue of 3 (p1 - p0).
glm::dquat bezier(const glm::dquat& q0, const glm::dquat& q1, const glm::dquat& q2, const glm::dquat& q3, double t);

// A C1 spline through key orientations: Catmull-Rom on the sphere, each segment a Bezier whose inner
// control points are q_i exp(+-w_i / 3), where the body-frame tangent at key i is
// w_i = (log(q_i^-1 q_{i+1}) - log(q_i^-1 q_{i-1})) / 2 (one-sided at the first and last key). Neighbouring
// keys are first brought into one hemisphere, so the spline takes the short way between keys.
class OrientationSpline {
 public:
  // At least one key; fewer than two gives a constant.
  explicit OrientationSpline(std::vector<glm::dquat> keys);
  // u in [0, key_count() - 1]: key i at u = i. Clamped outside.
  glm::dquat evaluate(double u) const;
  int key_count() const { return static_cast<int>(keys_.size()); }

 private:
  std::vector<glm::dquat> keys_;
  std::vector<glm::dquat> out_control_;  // q_i exp(w_i / 3)
  std::vector<glm::dquat> in_control_;   // q_i exp(-w_i / 3)
};

// The angular speed of an orientation curve at t, in radians per unit t, by a central difference of
// angle_between over [t - h, t + h] (one-sided at t = 0 and 1 when clamp01 is set).
double angular_speed(const std::function<glm::dquat(double)>& curve, double t, double h = 1e-6, bool clamp01 = true);

}  // namespace qv
