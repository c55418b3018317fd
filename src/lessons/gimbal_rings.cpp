#include "lessons/gimbal_rings.h"

#include <algorithm>
#include <cmath>

namespace qv {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dvec3 unit_axis(int i) {
  glm::dvec3 e(0.0);
  e[i] = 1.0;
  return e;
}

glm::dquat elementary(int axis, double angle_rad) { return glm::angleAxis(angle_rad, unit_axis(axis)); }

}  // namespace

GimbalRings gimbal_rings(const glm::dvec3& angles_rad, const EulerConvention& convention) {
  // The equivalent intrinsic sequence: its first rotation is the outermost ring.
  int axes[3] = {convention.axes[0], convention.axes[1], convention.axes[2]};
  glm::dvec3 angles = angles_rad;
  if (!convention.intrinsic) {
    std::swap(axes[0], axes[2]);
    std::swap(angles[0], angles[2]);
  }
  GimbalRings out;
  glm::dquat frame(1.0, 0.0, 0.0, 0.0);
  for (int i = 0; i < 3; ++i) {
    frame = frame * elementary(axes[i], angles[i]);
    GimbalRing& ring = out.rings[i];
    ring.axis_index = axes[i];
    ring.angle_rad = angles[i];
    ring.axis = frame * unit_axis(axes[i]);  // the ring's own turn leaves its axis where its parent put it
    ring.u = frame * unit_axis((axes[i] + 1) % 3);
    ring.v = frame * unit_axis((axes[i] + 2) % 3);
  }
  out.alignment = std::min(1.0, std::abs(glm::dot(out.rings[0].axis, out.rings[2].axis)));
  return out;
}

double gimbal_lock_margin_rad(double middle_angle_rad, const EulerConvention& convention) {
  if (convention.is_proper()) {
    double b = std::abs(std::remainder(middle_angle_rad, 2.0 * kPi));  // [0, pi]
    return std::min(b, kPi - b);
  }
  return std::abs(0.5 * kPi - std::abs(std::remainder(middle_angle_rad, kPi)));
}

glm::vec4 ring_axis_color(int axis_index) {
  const glm::vec4 colors[3] = {{0.95f, 0.3f, 0.3f, 1.0f}, {0.35f, 0.9f, 0.35f, 1.0f}, {0.4f, 0.55f, 1.0f, 1.0f}};
  return colors[std::clamp(axis_index, 0, 2)];
}

void append_ring_segments(const GimbalRing& ring, const glm::vec3& center, float r, const glm::vec4& color,
                          int segments, std::vector<WorldSegment>& out) {
  int n = std::max(8, segments);
  glm::vec3 u(ring.u), v(ring.v), axis(ring.axis);
  for (int k = 0; k < n; ++k) {
    float a0 = static_cast<float>(2.0 * kPi * k / n), a1 = static_cast<float>(2.0 * kPi * (k + 1) / n);
    out.push_back({center + r * (std::cos(a0) * u + std::sin(a0) * v),
                   center + r * (std::cos(a1) * u + std::sin(a1) * v), color});
  }
  // The pivots where the ring hangs in its parent: a short stub along its axis on both sides.
  out.push_back({center + r * 0.92f * axis, center + r * 1.08f * axis, color});
  out.push_back({center - r * 0.92f * axis, center - r * 1.08f * axis, color});
}

std::vector<WorldSegment> gimbal_ring_segments(const GimbalRings& rings, const glm::vec3& center,
                                               const std::array<float, 3>& radii, double highlight_rad,
                                               int segments_per_ring) {
  bool locked = rings.alignment >= std::cos(highlight_rad);
  std::vector<WorldSegment> out;
  out.reserve(3 * (static_cast<std::size_t>(std::max(8, segments_per_ring)) + 2));
  for (int i = 0; i < 3; ++i) {
    const GimbalRing& ring = rings.rings[i];
    glm::vec4 color = locked && i != 1 ? kRingWarningColor : ring_axis_color(ring.axis_index);
    append_ring_segments(ring, center, radii[i], color, segments_per_ring, out);
  }
  return out;
}

}  // namespace qv
