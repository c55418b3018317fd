// still_level.h: which simplified level (mesh_lod.h) a still frame may draw instead of the full mesh and
// still show the same picture. A level's error is how far its surface may lie from the full mesh's
// (meshoptimizer's quadric error, summed over the cascade, in the mesh's own units); projected at the
// nearest point of the model's bounding sphere it must stay below half a pixel, and the full mesh's
// triangles must be smaller than a pixel on average (more triangles than the pixels the sphere covers):
// only then does a level draw what the full mesh draws, for less. Pure: no GL, no state.
//
// Conventions: view space is OpenGL's (the camera at the origin looking down -Z); `model_view` takes the
// mesh's coordinates there (a rigid motion, possibly uniformly scaled: the largest column length is taken);
// `projection` is a glm::perspective or glm::ortho matrix; the viewport in pixels is what it maps onto.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "mesh/mesh_data.h"

namespace qv {

// The largest error a still frame's level may have, in pixels on screen.
inline constexpr float kMaxStillLevelErrorPx = 0.5f;

// Where the mesh is drawn, and how large.
struct StillLevelView {
  std::size_t full_triangles = 0;  // the full mesh's
  Bounds bounds;                   // the mesh's bounding sphere, in its own units
  glm::mat4 model_view{1.0f};
  glm::mat4 projection{1.0f};
  glm::ivec2 viewport_px{0, 0};
};

// How many pixels on screen a length of one mesh unit may cover at most anywhere on the bounding sphere
// inside the view; infinite when the sphere reaches the camera's plane (z = 0 in view space) or the input
// means nothing (NaN, an empty viewport, a degenerate projection).
float pixels_per_unit_at_most(const StillLevelView& view);

// 0 for the full mesh, else the coarsest level (numbered from 1, as GpuMesh numbers them) whose error is
// below kMaxStillLevelErrorPx. `level_errors`: per level, finest first, in the mesh's units (LodLevel::error
// times the bounding radius). A level with a negative or non-finite error is never chosen.
int choose_still_level(const std::vector<float>& level_errors, const StillLevelView& view);

}  // namespace qv
