#include "trackball/canonical_orientations.h"

#include <cmath>

namespace qv {
namespace {

std::array<glm::quat, 24> make_canonical_orientations() {
  std::array<glm::quat, 24> out{};
  int n = 0;
  auto add = [&](float w, float x, float y, float z) { out[n++] = glm::quat(w, x, y, z); };
  // One component 1: identity and the three half turns about the axes.
  add(1, 0, 0, 0);
  add(0, 1, 0, 0);
  add(0, 0, 1, 0);
  add(0, 0, 0, 1);
  // Two components +-1/sqrt(2): quarter turns about the axes and half turns about the face diagonals.
  // The first non-zero component is kept positive so each rotation appears once.
  const float h = static_cast<float>(1.0 / std::sqrt(2.0));
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      for (float s : {1.0f, -1.0f}) {
        float c[4] = {0, 0, 0, 0};
        c[i] = h;
        c[j] = s * h;
        add(c[0], c[1], c[2], c[3]);
      }
    }
  }
  // All four +-1/2 with w = +1/2: the thirds of a turn about the cube's diagonals.
  for (float sx : {1.0f, -1.0f}) {
    for (float sy : {1.0f, -1.0f}) {
      for (float sz : {1.0f, -1.0f}) add(0.5f, 0.5f * sx, 0.5f * sy, 0.5f * sz);
    }
  }
  return out;
}

}  // namespace

const std::array<glm::quat, 24>& canonical_orientations() {
  static const std::array<glm::quat, 24> orientations = make_canonical_orientations();
  return orientations;
}

glm::quat nearest_canonical_orientation(const glm::quat& q) {
  const auto& all = canonical_orientations();
  glm::quat best = all[0];
  float best_dot = -1.0f;
  for (const glm::quat& c : all) {
    const float d = std::fabs(glm::dot(q, c));
    if (d > best_dot) {
      best_dot = d;
      best = c;
    }
  }
  return glm::dot(q, best) < 0.0f ? -best : best;
}

}  // namespace qv
