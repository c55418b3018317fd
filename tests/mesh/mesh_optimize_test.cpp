// Tests of mesh/mesh_optimize.h: the optimised mesh draws the same thing (the same triangles per submesh
// as records of whole vertices, each triangle in its own vertex order; BLEND submeshes, lines and points in
// their order), its triangles reuse vertices better by a FIFO cache model written here, its vertices are
// numbered in first-use order, and meshes that break MeshData's rules are left alone.
#include "mesh/mesh_optimize.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "mesh/mesh_bounds.h"
#include "mesh/shapes.h"

namespace qv {
namespace {

// Everything a vertex carries, as one comparable value (absent arrays read as zeros).
using VertexRecord = std::array<float, 16>;

VertexRecord record(const MeshData& m, std::uint32_t v) {
  const glm::vec3 p = m.positions[v], n = m.normals[v];
  const glm::vec4 c = m.colors.empty() ? glm::vec4(0.0f) : m.colors[v];
  const glm::vec2 uv = m.texcoords.empty() ? glm::vec2(0.0f) : m.texcoords[v];
  const glm::vec4 t = m.tangents.empty() ? glm::vec4(0.0f) : m.tangents[v];
  return {p.x, p.y, p.z, n.x, n.y, n.z, c.r, c.g, c.b, c.a, uv.x, uv.y, t.x, t.y, t.z, t.w};
}

// The primitives of indices[first, first + count), `per` indices each, as records of their vertices.
std::vector<std::vector<VertexRecord>> primitives(const MeshData& m, const std::vector<std::uint32_t>& indices,
                                                  std::uint32_t first, std::uint32_t count, int per) {
  std::vector<std::vector<VertexRecord>> out;
  for (std::uint32_t i = first; i + per <= first + count; i += per) {
    std::vector<VertexRecord> p;
    for (int k = 0; k < per; ++k) p.push_back(record(m, indices[i + k]));
    out.push_back(p);
  }
  return out;
}

std::vector<std::vector<VertexRecord>> sorted(std::vector<std::vector<VertexRecord>> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// Vertices a FIFO post-transform cache of `size` entries transforms for the triangle list: the classic
// model (a GPU's, roughly; llvmpipe re-transforms per batch instead), independent of meshoptimizer's.
std::size_t fifo_transforms(const std::vector<std::uint32_t>& indices, std::size_t size) {
  std::deque<std::uint32_t> cache;
  std::size_t transformed = 0;
  for (std::uint32_t v : indices) {
    if (std::find(cache.begin(), cache.end(), v) != cache.end()) continue;
    ++transformed;
    cache.push_back(v);
    if (cache.size() > size) cache.pop_front();
  }
  return transformed;
}

MeshData shuffled_sphere(std::size_t triangles) {
  MeshData m = make_uv_sphere(triangles);
  std::mt19937 random(3);
  const std::size_t count = m.indices.size() / 3;
  for (std::size_t i = count; i > 1; --i) {
    const std::size_t j = std::uniform_int_distribution<std::size_t>(0, i - 1)(random);
    for (int k = 0; k < 3; ++k) std::swap(m.indices[3 * (i - 1) + k], m.indices[3 * j + k]);
  }
  return m;
}

// A small model with every attribute, three triangle submeshes (one BLEND), lines, points and a vertex no
// index uses.
MeshData mixed_model() {
  MeshData m = make_uv_sphere(600);
  const std::size_t n = m.positions.size();
  for (std::size_t v = 0; v < n; ++v) {
    const float f = static_cast<float>(v);
    m.colors.push_back({f / n, 1.0f - f / n, 0.5f, 1.0f});
    m.texcoords.push_back({f * 0.01f, f * 0.02f});
    m.tangents.push_back({1.0f, 0.0f, 0.0f, v % 2 ? 1.0f : -1.0f});
  }
  m.positions.push_back({5.0f, 5.0f, 5.0f});  // used by nothing
  m.normals.push_back({0.0f, 0.0f, 1.0f});
  m.colors.push_back({1.0f, 0.0f, 0.0f, 1.0f});
  m.texcoords.push_back({0.5f, 0.5f});
  m.tangents.push_back({0.0f, 1.0f, 0.0f, 1.0f});
  m.materials.resize(3);
  m.materials[2].alpha_mode = AlphaMode::blend;
  const auto third = static_cast<std::uint32_t>(m.indices.size() / 9 * 3);
  m.submeshes = {
      {0, third, 0}, {third, third, 2}, {2 * third, static_cast<std::uint32_t>(m.indices.size()) - 2 * third, 1}};
  std::reverse(m.indices.begin(), m.indices.end());  // a worse order to start from (windings reversed too)
  for (std::uint32_t v = 0; v + 7 < n; v += 7) m.line_indices.insert(m.line_indices.end(), {v, v + 3});
  m.line_submeshes = {{0, static_cast<std::uint32_t>(m.line_indices.size()), 1}};
  for (std::uint32_t v = 1; v < n; v += 11) m.point_indices.push_back(v);
  m.point_submeshes = {{0, static_cast<std::uint32_t>(m.point_indices.size()), -1}};
  m.bounds = bounds_of_points(m.positions);
  return m;
}

void expect_unchanged(const MeshData& a, const MeshData& b) {
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.colors, b.colors);
  EXPECT_EQ(a.texcoords, b.texcoords);
  EXPECT_EQ(a.tangents, b.tangents);
  EXPECT_EQ(a.indices, b.indices);
  EXPECT_EQ(a.line_indices, b.line_indices);
  EXPECT_EQ(a.point_indices, b.point_indices);
}

TEST(MeshOptimize, ShuffledSphereKeepsItsTrianglesAndReusesVerticesThreeTimesBetter) {
  const MeshData before = shuffled_sphere(20000);
  MeshData after = before;
  optimize_for_drawing(after);
  ASSERT_EQ(after.positions.size(), before.positions.size());
  ASSERT_EQ(after.indices.size(), before.indices.size());
  const auto all = static_cast<std::uint32_t>(before.indices.size());
  EXPECT_EQ(sorted(primitives(after, after.indices, 0, all, 3)), sorted(primitives(before, before.indices, 0, all, 3)));
  // A shuffled list transforms nearly 3 vertices a triangle; a cache-friendly one well under 1.
  const double triangles = static_cast<double>(before.triangle_count());
  const double before_per_triangle = static_cast<double>(fifo_transforms(before.indices, 16)) / triangles;
  const double after_per_triangle = static_cast<double>(fifo_transforms(after.indices, 16)) / triangles;
  EXPECT_GT(before_per_triangle, 2.5);
  EXPECT_LT(after_per_triangle, 0.85);
}

TEST(MeshOptimize, VerticesAreNumberedInTheOrderTheTrianglesFirstUseThem) {
  MeshData m = shuffled_sphere(5000);
  optimize_for_drawing(m);
  std::uint32_t next = 0;
  std::vector<bool> seen(m.positions.size(), false);
  for (std::uint32_t v : m.indices) {
    if (seen[v]) continue;
    ASSERT_EQ(v, next) << "first use out of order";
    seen[v] = true;
    ++next;
  }
  EXPECT_EQ(next, m.positions.size());  // the sphere uses every vertex
}

TEST(MeshOptimize, EverySubmeshKeepsItsRangeMaterialAndTriangles) {
  const MeshData before = mixed_model();
  MeshData after = before;
  optimize_for_drawing(after);
  ASSERT_EQ(after.submeshes.size(), before.submeshes.size());
  for (std::size_t s = 0; s < before.submeshes.size(); ++s) {
    const Submesh& a = after.submeshes[s];
    const Submesh& b = before.submeshes[s];
    EXPECT_EQ(std::tie(a.first_index, a.index_count, a.material), std::tie(b.first_index, b.index_count, b.material));
    EXPECT_EQ(sorted(primitives(after, after.indices, a.first_index, a.index_count, 3)),
              sorted(primitives(before, before.indices, b.first_index, b.index_count, 3)))
        << "submesh " << s;
  }
  // The opaque submeshes were reordered (they started reversed), so the test above compared something.
  EXPECT_NE(primitives(after, after.indices, 0, before.submeshes[0].index_count, 3),
            primitives(before, before.indices, 0, before.submeshes[0].index_count, 3));
}

TEST(MeshOptimize, BlendSubmeshKeepsItsTriangleOrder) {
  const MeshData before = mixed_model();
  MeshData after = before;
  optimize_for_drawing(after);
  const Submesh& blend = before.submeshes[1];
  ASSERT_EQ(before.materials[std::size_t(blend.material)].alpha_mode, AlphaMode::blend);
  EXPECT_EQ(primitives(after, after.indices, blend.first_index, blend.index_count, 3),
            primitives(before, before.indices, blend.first_index, blend.index_count, 3));
}

TEST(MeshOptimize, LinesPointsAndUnusedVerticesAreKept) {
  const MeshData before = mixed_model();
  MeshData after = before;
  optimize_for_drawing(after);
  EXPECT_EQ(primitives(after, after.line_indices, 0, static_cast<std::uint32_t>(after.line_indices.size()), 2),
            primitives(before, before.line_indices, 0, static_cast<std::uint32_t>(before.line_indices.size()), 2));
  EXPECT_EQ(primitives(after, after.point_indices, 0, static_cast<std::uint32_t>(after.point_indices.size()), 1),
            primitives(before, before.point_indices, 0, static_cast<std::uint32_t>(before.point_indices.size()), 1));
  // Every vertex record is still there, the unused one included: a permutation of the vertices.
  std::vector<VertexRecord> a, b;
  for (std::uint32_t v = 0; v < after.positions.size(); ++v) a.push_back(record(after, v));
  for (std::uint32_t v = 0; v < before.positions.size(); ++v) b.push_back(record(before, v));
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
  EXPECT_EQ(after.positions.back(), glm::vec3(5.0f)) << "the unused vertex comes last";
}

TEST(MeshOptimize, MeshesThatBreakTheRulesAreLeftAlone) {
  MeshData out_of_range = shuffled_sphere(2000);
  out_of_range.indices[7] = static_cast<std::uint32_t>(out_of_range.positions.size());
  MeshData short_colors = shuffled_sphere(2000);
  short_colors.colors.assign(3, glm::vec4(1.0f));
  MeshData overlapping = shuffled_sphere(2000);
  overlapping.submeshes = {{0, 600, -1}, {300, 600, -1}};
  MeshData outside = shuffled_sphere(2000);
  outside.submeshes = {{0, static_cast<std::uint32_t>(outside.indices.size()) + 3, -1}};
  MeshData bad_line = mixed_model();
  bad_line.line_indices.back() = 1u << 30;
  for (const MeshData* broken : {&out_of_range, &short_colors, &overlapping, &outside, &bad_line}) {
    MeshData copy = *broken;
    optimize_for_drawing(copy);
    expect_unchanged(copy, *broken);
  }
  MeshData empty;
  optimize_for_drawing(empty);
  EXPECT_TRUE(empty.positions.empty());
}

}  // namespace
}  // namespace qv
