#include "render/read_depth.h"

#include <glad/gl.h>

namespace qv {

std::optional<float> read_depth_at(int x, int y, int width, int height) {
  if (x < 0 || y < 0 || x >= width || y >= height) return std::nullopt;
  float depth = 1.0f;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, height - 1 - y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  // The clear value is exactly 1; anything drawn is nearer.
  if (!(depth < 1.0f) || !(depth >= 0.0f)) return std::nullopt;
  return depth;
}

}  // namespace qv
