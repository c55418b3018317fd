#include "mesh/still_level.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace qv {
namespace {

constexpr float kUnbounded = std::numeric_limits<float>::infinity();
constexpr float kPi = 3.14159265358979f;

// A glm::perspective-style matrix: w_clip = -z_view.
bool is_perspective(const glm::mat4& p) { return p[2][3] == -1.0f && p[3][3] == 0.0f; }
bool is_orthographic(const glm::mat4& p) { return p[2][3] == 0.0f && p[3][3] == 1.0f; }

// Pixels per unit of x/z (perspective) or of view-space length (orthographic): the larger of the two axes.
float focal_px(const StillLevelView& in) {
  const float fx = std::abs(in.projection[0][0]) * 0.5f * static_cast<float>(in.viewport_px.x);
  const float fy = std::abs(in.projection[1][1]) * 0.5f * static_cast<float>(in.viewport_px.y);
  return std::max(fx, fy);
}

float largest_scale(const glm::mat4& m) {
  return std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
}

// The pixels the bounding sphere covers on screen, at most the viewport's.
float covered_pixels(const StillLevelView& in) {
  const float viewport = static_cast<float>(in.viewport_px.x) * static_cast<float>(in.viewport_px.y);
  const float radius = in.bounds.radius * largest_scale(in.model_view);
  float radius_px = focal_px(in) * radius;
  if (is_perspective(in.projection)) {
    // The silhouette's half angle has tangent r / sqrt(d^2 - r^2).
    const float depth = -(in.model_view * glm::vec4(in.bounds.center, 1.0f)).z;
    radius_px = depth > radius ? radius_px / std::sqrt(depth * depth - radius * radius) : kUnbounded;
  }
  return std::min(kPi * radius_px * radius_px, viewport);
}

}  // namespace

float pixels_per_unit_at_most(const StillLevelView& in) {
  const glm::mat4& p = in.projection;
  const float f = focal_px(in);
  const float scale = largest_scale(in.model_view);
  const float radius = in.bounds.radius * scale;
  if (in.viewport_px.x <= 0 || in.viewport_px.y <= 0 || !(f > 0.0f) || !std::isfinite(f) || !(radius > 0.0f) ||
      !std::isfinite(radius)) {
    return kUnbounded;
  }
  if (is_orthographic(p)) return f * scale;
  if (!is_perspective(p)) return kUnbounded;
  // A point at depth z and lateral offset (x, y) lands at f (x/z, y/z). Moved by e, it moves on screen by
  // f/z (e_x - (x/z) e_z, e_y - (y/z) e_z), at most f/z |e| sqrt(1 + (x/z)^2 + (y/z)^2); inside the view
  // |x/z| <= (1 + |P20|) / |P00| (an off-centre frustum shifts the range) and likewise for y.
  const float a = (1.0f + std::abs(p[2][0])) / std::abs(p[0][0]);
  const float b = (1.0f + std::abs(p[2][1])) / std::abs(p[1][1]);
  const float slant = std::sqrt(1.0f + a * a + b * b);
  // Nothing nearer than the near plane is drawn: z_near = P32 / (P22 - 1) for glm::perspective.
  const float near_plane = p[2][2] != 1.0f ? p[3][2] / (p[2][2] - 1.0f) : 0.0f;
  // A sphere reaching the eye's plane may hold geometry right at the near plane: no bound worth using.
  const float depth = -(in.model_view * glm::vec4(in.bounds.center, 1.0f)).z;
  if (!(depth - radius > 0.0f) || !std::isfinite(depth)) return kUnbounded;
  const float nearest = std::max(depth - radius, std::isfinite(near_plane) ? near_plane : 0.0f);
  return f * slant * scale / nearest;
}

int choose_still_level(const std::vector<float>& level_errors, const StillLevelView& in) {
  if (level_errors.empty()) return 0;
  const float px_per_unit = pixels_per_unit_at_most(in);
  if (!std::isfinite(px_per_unit)) return 0;
  // Triangles larger than a pixel: the full mesh costs little more than a level, and a level's larger
  // triangles would spread its normals and texture coordinates over more pixels.
  if (!(static_cast<float>(in.full_triangles) > covered_pixels(in))) return 0;
  for (std::size_t i = level_errors.size(); i > 0; --i) {
    const float error = level_errors[i - 1];
    if (error >= 0.0f && std::isfinite(error) && error * px_per_unit < kMaxStillLevelErrorPx)
      return static_cast<int>(i);
  }
  return 0;
}

}  // namespace qv
