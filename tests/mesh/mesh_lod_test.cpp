// Tests of mesh/mesh_lod.h: the interaction levels of a UV sphere against the analytic sphere (vertices
// on it, triangles close to it, the picture along each axis: area π r², the outline, no pinholes with back
// faces culled, almost no back faces when double-sided), the levels' shape (targets met, submeshes tiling
// the indices with their materials, indices in range), seams and material boundaries staying closed, the
// note, and the meshes that get no levels: few triangles, a triangle soup, flat shading, broken indices,
// a cancelled build.
#include "mesh/mesh_lod.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "mesh/mesh_bounds.h"
#include "mesh/shapes.h"
#include "mesh_properties.h"

namespace qv {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The level drawn as a mesh: the full mesh's vertices with the level's triangles.
MeshData level_mesh(const MeshData& mesh, const LodLevel& level) {
  MeshData drawn;
  drawn.positions = mesh.positions;
  drawn.indices = level.indices;
  drawn.submeshes = level.submeshes;
  return drawn;
}

// One submesh per original, in order, same materials, tiling the level's indices; whole triangles; every
// index names a vertex.
void expect_well_formed(const MeshData& mesh, const LodLevel& level) {
  ASSERT_EQ(level.submeshes.size(), mesh.submeshes.size());
  std::uint32_t next = 0;
  for (std::size_t k = 0; k < level.submeshes.size(); ++k) {
    EXPECT_EQ(level.submeshes[k].first_index, next) << "submesh " << k;
    EXPECT_EQ(level.submeshes[k].index_count % 3, 0u) << "submesh " << k;
    EXPECT_EQ(level.submeshes[k].material, mesh.submeshes[k].material) << "submesh " << k;
    next += level.submeshes[k].index_count;
  }
  EXPECT_EQ(next, level.indices.size());
  std::size_t out_of_range = 0;
  for (const std::uint32_t index : level.indices) out_of_range += index >= mesh.positions.size();
  EXPECT_EQ(out_of_range, 0u);
}

// Each level at most 1.5 times its target and fewer triangles than the one before (the full mesh first).
void expect_targets_met(const MeshData& mesh, const LodSet& set, const std::vector<std::size_t>& targets) {
  ASSERT_EQ(set.levels.size(), targets.size()) << set.note;
  std::size_t previous = mesh.triangle_count();
  for (std::size_t i = 0; i < set.levels.size(); ++i) {
    const std::size_t count = set.levels[i].triangle_count();
    EXPECT_LE(count, targets[i] * 3 / 2) << "level " << i;
    EXPECT_LT(count, previous) << "level " << i;
    EXPECT_GT(count, 0u) << "level " << i;
    previous = count;
  }
}

// What a kGrid × kGrid picture of [-1.1, 1.1]² shows, seen along an axis (0 x, 1 y, 2 z) from its plus
// (side +1) or minus (side -1) end in parallel projection: each pixel shows the triangle nearest the
// viewer whose projection holds the pixel's centre, kFront when its winding faces the viewer, else kBack.
// With cull, back faces are not drawn (single-sided materials).
enum Pixel : char { kEmpty, kFront, kBack };
constexpr int kGrid = 1024;
constexpr double kPixel = 2.2 / kGrid;
std::vector<char> picture(const MeshData& mesh, int axis, int side, bool cull) {
  std::vector<char> shown(kGrid * kGrid, kEmpty);
  std::vector<double> nearest(shown.size(), -1e30);
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const bool front = test::winding_normal(mesh, t)[axis] * static_cast<float>(side) > 0.0f;
    if (cull && !front) continue;
    double x[3], y[3], height[3];
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 p = test::corner(mesh, t, k);
      x[k] = (p[u] + 1.1) / kPixel;
      y[k] = (p[v] + 1.1) / kPixel;
      height[k] = p[axis] * side;  // larger is nearer the viewer
    }
    const double area = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
    if (area == 0.0) continue;
    const int x0 = std::max(0, static_cast<int>(std::min({x[0], x[1], x[2]})));
    const int x1 = std::min(kGrid - 1, static_cast<int>(std::max({x[0], x[1], x[2]})));
    const int y0 = std::max(0, static_cast<int>(std::min({y[0], y[1], y[2]})));
    const int y1 = std::min(kGrid - 1, static_cast<int>(std::max({y[0], y[1], y[2]})));
    for (int j = y0; j <= y1; ++j) {
      for (int i = x0; i <= x1; ++i) {
        double w[3];  // barycentric weights of the pixel centre, all of one sign inside
        for (int k = 0; k < 3; ++k) {
          const int l = (k + 1) % 3, m = (k + 2) % 3;
          w[m] = ((x[l] - x[k]) * (j + 0.5 - y[k]) - (y[l] - y[k]) * (i + 0.5 - x[k])) / area;
        }
        if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;
        const double h = w[0] * height[0] + w[1] * height[1] + w[2] * height[2];
        const std::size_t pixel = static_cast<std::size_t>(j) * kGrid + static_cast<std::size_t>(i);
        if (h <= nearest[pixel]) continue;
        nearest[pixel] = h;
        shown[pixel] = front ? kFront : kBack;
      }
    }
  }
  return shown;
}

std::size_t count_of(const std::vector<char>& shown, char what) { return std::count(shown.begin(), shown.end(), what); }
std::size_t covered(const std::vector<char>& shown) { return shown.size() - count_of(shown, kEmpty); }

// Pixels `a` covers and `b` does not.
std::size_t only_in(const std::vector<char>& a, const std::vector<char>& b) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < a.size(); ++i) count += a[i] != kEmpty && b[i] == kEmpty;
  return count;
}

// Triangles whose winding faces the sphere's centre.
std::size_t facing_inward(const MeshData& mesh) {
  std::size_t count = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const glm::dvec3 a(test::corner(mesh, t, 0)), b(test::corner(mesh, t, 1)), c(test::corner(mesh, t, 2));
    count += glm::dot(glm::cross(b - a, c - a), a + b + c) < 0.0;  // in double: some are slivers
  }
  return count;
}

// Triangles, each with its own three vertices (a copy shrunk towards its centre, so no two share a
// corner or a position), of a UV sphere of at least `triangles`.
MeshData triangle_soup(std::size_t triangles) {
  const MeshData sphere = make_uv_sphere(triangles);
  MeshData soup;
  for (std::size_t t = 0; t < sphere.triangle_count(); ++t) {
    const glm::vec3 centre =
        (test::corner(sphere, t, 0) + test::corner(sphere, t, 1) + test::corner(sphere, t, 2)) / 3.0f;
    for (int k = 0; k < 3; ++k) {
      soup.indices.push_back(static_cast<std::uint32_t>(soup.positions.size()));
      soup.positions.push_back(centre + 0.8f * (test::corner(sphere, t, k) - centre));
      soup.normals.push_back(glm::normalize(centre));
    }
  }
  soup.materials = sphere.materials;
  soup.submeshes.push_back(Submesh{0, static_cast<std::uint32_t>(soup.indices.size()), 0});
  soup.bounds = bounds_of_points(soup.positions);
  return soup;
}

// The sphere flat shaded: every triangle its own three vertices at the shared positions.
MeshData flat_shaded(const MeshData& sphere) {
  MeshData flat = sphere;
  flat.positions.clear();
  flat.normals.clear();
  flat.indices.clear();
  for (std::size_t t = 0; t < sphere.triangle_count(); ++t) {
    const glm::vec3 normal = glm::normalize(test::winding_normal(sphere, t));
    for (int k = 0; k < 3; ++k) {
      flat.indices.push_back(static_cast<std::uint32_t>(flat.positions.size()));
      flat.positions.push_back(test::corner(sphere, t, k));
      flat.normals.push_back(normal);
    }
  }
  return flat;
}

// The sphere with a texture seam: texcoords (azimuth / 2π, polar / π), and the vertices on the meridian
// of azimuth 0 duplicated (u = 1) for the triangles that close the ring, as an exporter writes it.
MeshData seamed(const MeshData& sphere) {
  MeshData mesh = sphere;
  for (const glm::vec3& p : mesh.positions) {
    float u = std::atan2(p.z, p.x) / glm::two_pi<float>();
    if (u < 0.0f) u += 1.0f;
    mesh.texcoords.emplace_back(u, std::acos(glm::clamp(p.y, -1.0f, 1.0f)) / glm::pi<float>());
  }
  const auto on_seam = [&](std::uint32_t v) { return mesh.positions[v].z == 0.0f && mesh.positions[v].x > 0.0f; };
  std::vector<std::uint32_t> copy_of(mesh.positions.size(), ~0u);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    bool closes_ring = false;
    for (int k = 0; k < 3; ++k) closes_ring |= mesh.texcoords[mesh.indices[3 * t + k]].x > 0.5f;
    if (!closes_ring) continue;
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& v = mesh.indices[3 * t + k];
      if (!on_seam(v)) continue;
      if (copy_of[v] == ~0u) {
        copy_of[v] = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back(mesh.positions[v]);
        mesh.normals.push_back(mesh.normals[v]);
        mesh.texcoords.emplace_back(1.0f, mesh.texcoords[v].y);
      }
      v = copy_of[v];
    }
  }
  return mesh;
}

// The sphere cut into latitude bands (centroid y above 0.3, between, below -0.3), one submesh each with
// its own copies of the vertices, as glTF primitives are; materials 2, 0, 1 in that order.
MeshData banded(const MeshData& sphere) {
  MeshData mesh;
  mesh.materials = {sphere.materials[0], sphere.materials[0], sphere.materials[0]};
  const int material_of_band[3] = {2, 0, 1};
  for (int band = 0; band < 3; ++band) {
    std::vector<std::uint32_t> copy_of(sphere.positions.size(), ~0u);
    const auto first = static_cast<std::uint32_t>(mesh.indices.size());
    for (std::size_t t = 0; t < sphere.triangle_count(); ++t) {
      const float y = (test::corner(sphere, t, 0).y + test::corner(sphere, t, 1).y + test::corner(sphere, t, 2).y) / 3;
      if ((y > 0.3f ? 0 : y < -0.3f ? 2 : 1) != band) continue;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = sphere.indices[3 * t + k];
        if (copy_of[v] == ~0u) {
          copy_of[v] = static_cast<std::uint32_t>(mesh.positions.size());
          mesh.positions.push_back(sphere.positions[v]);
          mesh.normals.push_back(sphere.normals[v]);
        }
        mesh.indices.push_back(copy_of[v]);
      }
    }
    mesh.submeshes.push_back(
        Submesh{first, static_cast<std::uint32_t>(mesh.indices.size()) - first, material_of_band[band]});
  }
  mesh.bounds = bounds_of_points(mesh.positions);
  return mesh;
}

// --- The sphere ---

// Levels of the unit sphere checked against the analytic sphere and against the full mesh's pictures.
void expect_sphere_levels(std::size_t requested, const std::vector<std::size_t>& expected_targets) {
  const MeshData sphere = make_uv_sphere(requested);
  const LodSet set = build_lod_levels(sphere);
  expect_targets_met(sphere, set, expected_targets);
  EXPECT_EQ(set.note.rfind("LOD ", 0), 0u) << set.note;
  std::vector<std::vector<char>> silhouettes, culled;  // culled: +x, -x, +y, -y, +z, -z
  for (int axis = 0; axis < 3; ++axis) {
    silhouettes.push_back(picture(sphere, axis, +1, false));
    culled.push_back(picture(sphere, axis, +1, true));
    culled.push_back(picture(sphere, axis, -1, true));
    // the picture itself against the disc's area π r²: the full mesh is within 0.01% of it
    EXPECT_NEAR(covered(silhouettes.back()) * kPixel * kPixel, glm::pi<double>(), 1e-3 * glm::pi<double>());
  }
  for (std::size_t i = 0; i < set.levels.size(); ++i) {
    SCOPED_TRACE("level " + std::to_string(i) + " of " + set.note);
    const LodLevel& level = set.levels[i];
    expect_well_formed(sphere, level);
    EXPECT_GE(level.error, 0.0f);
    EXPECT_LE(level.error, kMaxLodErrorOfRadius);
    const MeshData drawn = level_mesh(sphere, level);
    double worst_vertex = 0.0, worst_centre = 0.0;
    for (std::size_t t = 0; t < drawn.triangle_count(); ++t) {
      glm::dvec3 centre(0.0);
      for (int k = 0; k < 3; ++k) {
        const glm::dvec3 p(test::corner(drawn, t, k));
        worst_vertex = std::max(worst_vertex, std::abs(glm::length(p) - 1.0));
        centre += p / 3.0;
      }
      worst_centre = std::max(worst_centre, 1.0 - glm::length(centre));
    }
    EXPECT_LT(worst_vertex, 1e-6);  // the simplifier only moves vertices onto vertices
    EXPECT_LT(worst_centre, 0.01);  // no triangle sags more than 1% of the radius below the sphere
    for (int axis = 0; axis < 3; ++axis) {
      SCOPED_TRACE("seen along axis " + std::to_string(axis));
      // The silhouette: the level's outline is inscribed in the full mesh's, on average less than a
      // quarter of a pixel inside (a one-pixel ring is 2π r / pixel pixels).
      const std::vector<char> silhouette = picture(drawn, axis, +1, false);
      EXPECT_LE(only_in(silhouettes[axis], silhouette), glm::two_pi<double>() / kPixel / 4);
      EXPECT_EQ(only_in(silhouette, silhouettes[axis]), 0u);
      // No pinholes: drawn with back faces culled from either end, every pixel inside the outline that
      // the full mesh covers, the level covers.
      for (int end = 0; end < 2; ++end) {
        const std::vector<char> front = picture(drawn, axis, end == 0 ? +1 : -1, true);
        const std::vector<char>& full = culled[2 * static_cast<std::size_t>(axis) + static_cast<std::size_t>(end)];
        std::size_t pinholes = 0;
        for (std::size_t p = 0; p < front.size(); ++p) {
          pinholes += silhouette[p] != kEmpty && full[p] != kEmpty && front[p] == kEmpty;
        }
        EXPECT_EQ(pinholes, 0u) << (end == 0 ? "from +" : "from -");
      }
    }
  }
}

TEST(MeshLod, MillionTriangleSphereGetsBothLevelsCloseToTheTrueSphere) {
  expect_sphere_levels(1'000'000, {200'000, 50'000, 12'500});
}

// 201,600 triangles are within 1.25 times 200,000: only the 50,000 level is made.
TEST(MeshLod, TwoHundredThousandTriangleSphereGetsTheSmallerLevelsOnly) {
  expect_sphere_levels(200'000, {50'000, 12'500});
}

// meshoptimizer 0.18 turns ~1.5% of the sphere's triangles over where it folds the surface. Culled (the
// tests above) they do not show; a double-sided material draws them lit from behind, in 0.05-0.1% of the
// picture, so build_lod_levels drops them there. What is left to see of the inside: the gaps the folds
// leave, ~0.005%.
TEST(MeshLod, DoubleSidedSphereShowsAlmostNoBackFaces) {
  MeshData sphere = make_uv_sphere(200'000);
  sphere.materials[0].double_sided = true;
  const LodSet set = build_lod_levels(sphere);
  expect_targets_met(sphere, set, {50'000, 12'500});
  for (const LodLevel& level : set.levels) {
    const MeshData drawn = level_mesh(sphere, level);
    EXPECT_EQ(facing_inward(drawn), 0u);
    for (int axis = 0; axis < 3; ++axis) {
      for (const int end : {+1, -1}) {
        const std::vector<char> shown = picture(drawn, axis, end, false);
        EXPECT_LE(count_of(shown, kBack), covered(shown) / 5000) << "axis " << axis << " end " << end;
      }
    }
  }
}

TEST(MeshLod, NoteListsTheLevelsAndTheirErrors) {
  const LodSet set = build_lod_levels(make_uv_sphere(100'000), {20'000, 5'000});
  ASSERT_EQ(set.levels.size(), 2u) << set.note;
  const auto percent = [](float fraction) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2g%%", 100.0 * fraction);
    return std::string(text);
  };
  const std::size_t a = set.levels[0].triangle_count(), b = set.levels[1].triangle_count();
  ASSERT_TRUE(a >= 10'000 && a < 30'000 && b >= 1'000 && b < 7'500) << set.note;
  const auto grouped = [](std::size_t n) {
    return std::to_string(n / 1000) + "," + std::to_string(n % 1000 + 1000).substr(1);
  };
  EXPECT_EQ(set.note, "LOD " + grouped(a) + " and " + grouped(b) + " triangles (error " + percent(set.levels[0].error) +
                          " and " + percent(set.levels[1].error) + " of the radius)");
}

TEST(MeshLod, FewTrianglesGetNoLevels) {
  const MeshData sphere = make_uv_sphere(1000);  // 1,088 triangles
  const LodSet set = build_lod_levels(sphere);
  EXPECT_TRUE(set.levels.empty());
  EXPECT_EQ(set.note, "full mesh (1,088 triangles: few enough)");
  // 15,000 triangles are within 1.25 times the smallest default target too
  EXPECT_TRUE(build_lod_levels(make_uv_sphere(15'000)).levels.empty());
}

// --- What must not break ---

TEST(MeshLod, TextureSeamDoesNotTear) {
  const MeshData mesh = seamed(make_uv_sphere(100'000));
  ASSERT_GT(mesh.positions.size(), make_uv_sphere(100'000).positions.size());  // the seam is there
  ASSERT_EQ(test::unmatched_edges(mesh), 0u);
  const LodSet set = build_lod_levels(mesh, {10'000});
  expect_targets_met(mesh, set, {10'000});
  for (const LodLevel& level : set.levels) {
    expect_well_formed(mesh, level);
    EXPECT_EQ(test::unmatched_edges(level_mesh(mesh, level)), 0u);
  }
}

// Simplified on each side on its own, a boundary between materials would open unless its vertices stay.
// A strong reduction (20,000 to 2,000 triangles) moves the boundaries if anything does.
TEST(MeshLod, MaterialsStayPerSubmeshAndTheirBoundariesStayClosed) {
  const MeshData mesh = banded(make_uv_sphere(20'000));
  ASSERT_EQ(mesh.submeshes.size(), 3u);
  ASSERT_EQ(test::unmatched_edges(mesh), 0u);
  const LodSet set = build_lod_levels(mesh, {2'000});
  expect_targets_met(mesh, set, {2'000});
  for (const LodLevel& level : set.levels) {
    expect_well_formed(mesh, level);
    EXPECT_EQ(test::unmatched_edges(level_mesh(mesh, level)), 0u);
    // each submesh's triangles use only the vertices its original used (the bands share none)
    for (std::size_t k = 0; k < level.submeshes.size(); ++k) {
      const Submesh& original = mesh.submeshes[k];
      std::vector<bool> used(mesh.positions.size(), false);
      for (std::uint32_t i = 0; i < original.index_count; ++i) used[mesh.indices[original.first_index + i]] = true;
      std::size_t foreign = 0;
      for (std::uint32_t i = 0; i < level.submeshes[k].index_count; ++i) {
        foreign += !used[level.indices[level.submeshes[k].first_index + i]];
      }
      EXPECT_EQ(foreign, 0u);
    }
  }
}

TEST(MeshLod, TriangleSoupIsLeftWholeAndTheNoteSaysWhy) {
  const MeshData soup = triangle_soup(300'000);
  const LodSet set = build_lod_levels(soup);
  EXPECT_TRUE(set.levels.empty()) << set.note;
  EXPECT_EQ(set.note, "full mesh (simplification could not reduce it: its triangles are mostly disconnected)");
}

TEST(MeshLod, FlatShadedMeshIsLeftWholeAndTheNoteSaysWhy) {
  const MeshData flat = flat_shaded(make_uv_sphere(100'000));
  const LodSet set = build_lod_levels(flat, {20'000});
  EXPECT_TRUE(set.levels.empty()) << set.note;
  EXPECT_TRUE(contains(set.note, "flat shading")) << set.note;
}

TEST(MeshLod, BrokenIndicesGetNoLevelsAndNoCrash) {
  MeshData mesh = make_uv_sphere(100'000);
  mesh.indices[12345] = static_cast<std::uint32_t>(mesh.positions.size());
  LodSet set = build_lod_levels(mesh, {20'000});
  EXPECT_TRUE(set.levels.empty());
  EXPECT_EQ(set.note, "full mesh (an index is past the vertices)");

  mesh = make_uv_sphere(100'000);
  mesh.submeshes[0].index_count += 3;
  set = build_lod_levels(mesh, {20'000});
  EXPECT_TRUE(set.levels.empty());
  EXPECT_EQ(set.note, "full mesh (a submesh runs past the indices)");

  EXPECT_EQ(build_lod_levels(MeshData{}).note, "full mesh (0 triangles: few enough)");
}

TEST(MeshLod, CancelledBuildIsEmpty) {
  const MeshData sphere = make_uv_sphere(100'000);
  std::atomic<bool> cancel{true};
  const LodSet cancelled = build_lod_levels(sphere, {20'000}, &cancel);
  EXPECT_TRUE(cancelled.levels.empty());
  EXPECT_EQ(cancelled.note, "cancelled");
  cancel = false;
  EXPECT_EQ(build_lod_levels(sphere, {20'000}, &cancel).levels.size(), 1u);
}

}  // namespace
}  // namespace qv
