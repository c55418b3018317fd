// world_segment.h: what the panels ask the viewer to draw in the scene for one frame: line segments in
// world units (gimbal rings, interpolation strips' labels) and ghost copies of the model. The panels
// make no GL calls; the viewer turns these into its own line batch and extra mesh draws.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace qv {

struct WorldSegment {
  glm::vec3 a{0.0f};
  glm::vec3 b{0.0f};
  glm::vec4 color{1.0f};  // linear RGBA
  bool operator==(const WorldSegment& o) const { return a == o.a && b == o.b && color == o.color; }
};

// The model drawn again: turned by `orientation` about its pivot, then shrunk by `scale` about the
// pivot and moved by `offset` (world units). scale 1 and offset 0 overlay the model exactly.
struct GhostCopy {
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // unit
  glm::vec3 offset{0.0f};
  float scale = 1.0f;  // > 0
  bool operator==(const GhostCopy& o) const {
    return orientation == o.orientation && offset == o.offset && scale == o.scale;
  }
};

}  // namespace qv
