#include "lessons/quaternion_space.h"

#include <algorithm>
#include <cmath>

namespace qv {
namespace {

constexpr double kDegToRad = 0.017453292519943295;

}  // namespace

BallPoint ball_point(const glm::dquat& q) { return {q.w >= 0.0, glm::dvec3(q.x, q.y, q.z)}; }

std::vector<BallSegment> ball_segments(const std::vector<glm::dquat>& path) {
  std::vector<BallSegment> out;
  for (std::size_t n = 1; n < path.size(); ++n) {
    const glm::dquat& a = path[n - 1];
    const glm::dquat& b = path[n];
    const BallPoint pa = ball_point(a), pb = ball_point(b);
    if (pa.upper == pb.upper) {
      out.push_back({pa.upper, pa.v, pb.v});
      continue;
    }
    // w goes through 0 between them: the point of the great arc where it does, normalised onto S3.
    const double s = a.w / (a.w - b.w);
    glm::dquat c = (1.0 - s) * a + s * b;
    const double len = std::sqrt(glm::dot(c, c));
    const glm::dvec3 edge = len > 0.0 ? glm::dvec3(c.x, c.y, c.z) / len : pa.v;
    out.push_back({pa.upper, pa.v, edge});
    out.push_back({pb.upper, edge, pb.v});
  }
  return out;
}

glm::dquat belt_trick_orientation(const glm::dquat& q0, const glm::dvec3& axis, double phi_deg) {
  const double half = 0.5 * phi_deg * kDegToRad;
  const glm::dquat turn(std::cos(half), std::sin(half) * axis.x, std::sin(half) * axis.y, std::sin(half) * axis.z);
  return turn * q0;
}

std::vector<glm::dquat> method_path(InterpolationMethod method, const InterpolationSetup& setup, int count) {
  const OrientationCurve curve = [&](double t) { return interpolate(method, setup, t); };
  std::vector<glm::dquat> path;
  for (const OrientationSample& sample : sample_orientation_path(curve, setup.from, std::max(count, 1)))
    if (sample.q) path.push_back(*sample.q);
  return path;
}

bool advance_belt_trick(BeltTrick& belt, double dt_s) {
  if (!belt.playing || !(dt_s > 0.0) || !std::isfinite(dt_s)) return false;
  belt.phi_deg = std::min(720.0, belt.phi_deg + belt.speed_deg_s * dt_s);
  if (belt.phi_deg >= 720.0) belt.playing = false;
  return true;
}

}  // namespace qv
