// mesh_lod.h: simplified versions of a mesh's triangles, drawn while the user drags so interaction stays
// smooth on big models; at rest the full mesh is drawn. Built with meshoptimizer's edge-collapse simplifier
// (Garland and Heckbert's quadric error metric), which only collapses vertices onto vertices: a level
// reuses the full mesh's vertex arrays and never moves a point.
//
// How the simplifier is used (meshoptimizer 0.18, Debian's):
// - One call per triangle submesh, on a compact copy of the vertices that submesh uses. 0.18 matches
//   vertices by position over the whole vertex array it is given, so a call over the shared arrays would
//   lock every vertex whose position another submesh also holds.
// - Attribute seams (vertices duplicated at one position for another normal or texcoord) are joined by
//   that position match and collapse together, so they do not tear. A corner shared by more than two
//   copies (a flat-shaded mesh: every triangle its own three vertices) is locked by 0.18: such a mesh
//   does not simplify.
// - meshopt_SimplifyLockBorder: borders stay where they are. On a closed surface there are none; what
//   it locks are the edges where one material meets another (simplified on each side independently they
//   would open cracks) and the rims of open surfaces (part of the silhouette). It also stops the
//   simplifier from collapsing disconnected triangles away one by one.
// - 0.18 turns a few triangles over where it folds the surface (zeux/meshoptimizer#346; ~1.5% of a UV
//   sphere's). Back-face culling hides them behind their neighbours; for double-sided materials, which
//   would draw them lit from behind, they are dropped.
// - The error budget is kMaxLodErrorOfRadius of the bounding radius for the whole cascade.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/mesh_data.h"

namespace qv {

// The largest geometric error a level may have, as a fraction of the mesh's bounding radius: ~4 px when
// the model fills an 800 px tall window, and only while the model turns.
inline constexpr float kMaxLodErrorOfRadius = 0.01f;

// One simplified version of a mesh's triangles: indices into the SAME vertex arrays as the full mesh
// (positions, normals, ... unchanged), one Submesh per original triangle submesh in the same order and
// with the same material (first_index relative to this level's indices; a submesh may become empty).
// Lines and points are not simplified: a level replaces `indices`/`submeshes` only.
struct LodLevel {
  std::vector<std::uint32_t> indices;
  std::vector<Submesh> submeshes;
  std::size_t triangle_count() const { return indices.size() / 3; }
  // meshoptimizer's result error as a fraction of the mesh's bounding radius (0..1), summed over the
  // cascade that made this level: a bound on how far the level's surface is from the full mesh's.
  float error = 0.0f;
};

struct LodSet {
  std::vector<LodLevel> levels;  // finest first, coarsest last; empty = interaction uses the full mesh
  std::string note;              // one line for `info` saying what was built or why nothing was
};

// Levels at or below each target triangle count, built in cascade (each from the previous level, which is
// faster than from the full mesh). A target is skipped when the mesh or the previous level has at most
// 1.25 times its triangles, so a mesh of at most 15,625 triangles gets no levels with the default targets
// ("few enough"). Each submesh gets a share of the target proportional to its share of the triangles. A
// level is dropped (and the note says why) when it stays above 1.5 times its target, is not at least 1.25
// times smaller than what it was made from, or would have no triangles; the next target is then tried
// from the last level kept. `cancel` is read between submeshes and levels; once it is true the result is
// an empty set (note "cancelled"). The 1M-triangle sphere takes ~0.7 s and ~130 MB more at the peak,
// most of both inside meshoptimizer (tests/bench/mesh_lod_bench.cpp).
LodSet build_lod_levels(const MeshData& mesh, const std::vector<std::size_t>& targets = {200000, 50000, 12500},
                        const std::atomic<bool>* cancel = nullptr);

}  // namespace qv
