// world_segment.h: what the panels ask the viewer to draw in the scene for one frame: line segments in
// world units, solid rings (the gimbals), text labels at points of the scene and ghost copies of the
// model. The panels make no GL calls; the viewer turns these into its own line batch, mesh draws and
// text over the view.
#pragma once

#include <string>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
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

// A solid, lit ring (a torus): its circle of `radius` around `center` in the plane of the unit vectors u
// and v (orthogonal; the ring's axis is u x v), world units. The tube's thickness is a fixed fraction of
// the radius (the viewer's torus).
struct SceneRing {
  glm::vec3 center{0.0f};
  glm::vec3 u{1.0f, 0.0f, 0.0f};
  glm::vec3 v{0.0f, 1.0f, 0.0f};
  float radius = 1.0f;
  glm::vec4 color{1.0f};
  bool operator==(const SceneRing& o) const {
    return center == o.center && u == o.u && v == o.v && radius == o.radius && color == o.color;
  }
};

// Text drawn over the view at a point of the scene (world units, as the rings are: the object turned).
// anchor: which point of the text sits there, (0, 0) its top-left, (0.5, 0.5) its centre.
struct SceneLabel {
  glm::vec3 at{0.0f};
  std::string text;
  glm::vec4 color{1.0f};
  glm::vec2 anchor{0.5f, 0.5f};
  bool operator==(const SceneLabel& o) const {
    return at == o.at && text == o.text && color == o.color && anchor == o.anchor;
  }
};

}  // namespace qv
