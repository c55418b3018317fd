#include "mesh/shapes.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "mesh/mesh_bounds.h"

namespace qv {
namespace {

using Triangle = std::array<glm::vec3, 3>;

// Collects flat-shaded triangles per material, then lays them out one submesh per material.
class FlatMeshBuilder {
 public:
  explicit FlatMeshBuilder(std::size_t material_count) : by_material_(material_count) {}

  void triangle(int material, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    by_material_.at(static_cast<std::size_t>(material)).push_back({a, b, c});
  }

  // a, b, c, d counter-clockwise seen from outside; split along a-c.
  void quad(int material, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    triangle(material, a, b, c);
    triangle(material, a, c, d);
  }

  // A deformed cube: corner i = x + 2y + 4z with bits meaning (-x|+x, bottom|top, back|front). As long as
  // the deformation keeps that orientation (no mirroring), the unit cube's outward windings stay outward.
  void box(int material, const std::array<glm::vec3, 8>& c) {
    quad(material, c[0], c[4], c[6], c[2]);  // -X
    quad(material, c[1], c[3], c[7], c[5]);  // +X
    quad(material, c[0], c[1], c[5], c[4]);  // -Y
    quad(material, c[2], c[6], c[7], c[3]);  // +Y
    quad(material, c[0], c[2], c[3], c[1]);  // -Z
    quad(material, c[4], c[5], c[7], c[6]);  // +Z
  }

  MeshData finish(std::vector<Material> materials) const {
    assert(materials.size() == by_material_.size());
    MeshData mesh;
    mesh.materials = std::move(materials);
    for (std::size_t m = 0; m < by_material_.size(); ++m) {
      Submesh submesh;
      submesh.first_index = static_cast<std::uint32_t>(mesh.indices.size());
      submesh.material = static_cast<int>(m);
      for (const Triangle& t : by_material_[m]) {
        const glm::vec3 cross = glm::cross(t[1] - t[0], t[2] - t[0]);
        assert(glm::length(cross) > 1e-8f && "degenerate triangle in a procedural shape");
        const glm::vec3 normal = glm::normalize(cross);
        for (const glm::vec3& p : t) {
          mesh.indices.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
          mesh.positions.push_back(p);
          mesh.normals.push_back(normal);
        }
      }
      submesh.index_count = static_cast<std::uint32_t>(mesh.indices.size()) - submesh.first_index;
      if (submesh.index_count > 0) mesh.submeshes.push_back(submesh);
    }
    mesh.bounds = bounds_of_points(mesh.positions);
    return mesh;
  }

 private:
  std::vector<std::vector<Triangle>> by_material_;
};

enum AircraftMaterial : int { body, belly, tail_cap, nose, port_wing, starboard_wing, fin, canopy, tailplane };

Material make_material(const char* name, glm::vec3 linear_rgb) {
  Material material;
  material.name = name;
  material.base_color_factor = glm::vec4(linear_rgb, 1.0f);
  material.metallic_factor = 0.0f;  // painted, not bare metal (as write_glb writes it)
  material.roughness_factor = 0.6f;
  return material;
}

// One cross-section of the fuselage: an ellipse in the plane z = const.
struct Station {
  float z;
  float half_width;
  float half_height;
  float center_y;
};

// Fuselage and nose cone: one closed loft. Rings run counter-clockwise seen from +Z (the front).
void add_fuselage(FlatMeshBuilder& builder) {
  constexpr int kSides = 24;
  // Tail (raised, as on real aircraft, so the fin sits high) to the root of the nose cone.
  const Station stations[] = {{-1.00f, 0.05f, 0.07f, 0.07f}, {-0.80f, 0.08f, 0.09f, 0.06f},
                              {-0.50f, 0.12f, 0.13f, 0.04f}, {-0.15f, 0.155f, 0.165f, 0.01f},
                              {0.30f, 0.16f, 0.17f, 0.0f},   {0.55f, 0.15f, 0.16f, 0.0f},
                              {0.72f, 0.12f, 0.13f, -0.01f}};
  const glm::vec3 nose_tip(0.0f, -0.02f, 1.0f);

  constexpr std::size_t kStations = std::size(stations);
  std::vector<std::array<glm::vec3, kSides>> rings(kStations);
  for (std::size_t s = 0; s < kStations; ++s) {
    for (int k = 0; k < kSides; ++k) {
      // half-step offset: a face, not an edge, on the top and bottom centre lines
      const float angle_rad = glm::two_pi<float>() * (static_cast<float>(k) + 0.5f) / kSides;
      rings[s][k] = glm::vec3(stations[s].half_width * std::cos(angle_rad),
                              stations[s].center_y + stations[s].half_height * std::sin(angle_rad), stations[s].z);
    }
  }
  for (std::size_t s = 0; s + 1 < kStations; ++s) {
    for (int k = 0; k < kSides; ++k) {
      const int next = (k + 1) % kSides;
      const glm::vec3 a = rings[s][k], b = rings[s][next], c = rings[s + 1][next], d = rings[s + 1][k];
      // downward-facing panels are the belly, so top and bottom differ in every side view
      const float facing_y = glm::normalize(glm::cross(c - a, d - b)).y;
      builder.quad(facing_y < -0.4f ? belly : body, a, b, c, d);
    }
  }
  const glm::vec3 tail_center(0.0f, stations[0].center_y, stations[0].z);
  for (int k = 0; k < kSides; ++k) {
    const int next = (k + 1) % kSides;
    builder.triangle(tail_cap, tail_center, rings[0][next], rings[0][k]);  // faces -Z
    builder.triangle(nose, rings[kStations - 1][k], rings[kStations - 1][next], nose_tip);
  }
}

// A wing or tailplane from x_inner to x_outer on one side; `sign` is +1 for port (+X), -1 for starboard.
// Each end is a rectangle: y from bottom to top, z from back to front.
struct WingEnd {
  float x, y_bottom, y_top, z_back, z_front;
};

void add_wing(FlatMeshBuilder& builder, int material, float sign, WingEnd root, WingEnd tip) {
  // corner bit 0 is the -x|+x side: on starboard the tip is the -x side
  const WingEnd& low_x = sign > 0 ? root : tip;
  const WingEnd& high_x = sign > 0 ? tip : root;
  std::array<glm::vec3, 8> c;
  for (int i = 0; i < 8; ++i) {
    const WingEnd& end = (i & 1) ? high_x : low_x;
    c[i] = glm::vec3(sign * end.x, (i & 2) ? end.y_top : end.y_bottom, (i & 4) ? end.z_front : end.z_back);
  }
  builder.box(material, c);
}

}  // namespace

MeshData make_aircraft() {
  std::vector<Material> materials = {make_material(kAircraftMaterialNames[body], {0.85f, 0.85f, 0.85f}),
                                     make_material(kAircraftMaterialNames[belly], {0.04f, 0.04f, 0.04f}),
                                     make_material(kAircraftMaterialNames[tail_cap], {0.30f, 0.30f, 0.30f}),
                                     make_material(kAircraftMaterialNames[nose], {0.60f, 0.02f, 0.45f}),
                                     make_material(kAircraftMaterialNames[port_wing], {0.60f, 0.02f, 0.45f}),
                                     make_material(kAircraftMaterialNames[starboard_wing], {0.02f, 0.50f, 0.45f}),
                                     make_material(kAircraftMaterialNames[fin], {0.90f, 0.70f, 0.02f}),
                                     make_material(kAircraftMaterialNames[canopy], {0.015f, 0.015f, 0.03f}),
                                     make_material(kAircraftMaterialNames[tailplane], {0.45f, 0.45f, 0.45f})};
  FlatMeshBuilder builder(materials.size());

  add_fuselage(builder);

  // Low, swept wings with dihedral; roots buried in the fuselage so no gap shows.
  const WingEnd wing_root{0.10f, -0.08f, -0.03f, -0.20f, 0.28f};
  const WingEnd wing_tip{1.00f, -0.02f, 0.00f, -0.10f, 0.05f};
  add_wing(builder, port_wing, +1.0f, wing_root, wing_tip);
  add_wing(builder, starboard_wing, -1.0f, wing_root, wing_tip);

  // Tailplanes overlap across the centre line instead of touching, so the two stay separate closed parts.
  const WingEnd tailplane_root{-0.03f, 0.05f, 0.08f, -0.99f, -0.76f};
  const WingEnd tailplane_tip{0.45f, 0.06f, 0.075f, -0.98f, -0.88f};
  add_wing(builder, tailplane, +1.0f, tailplane_root, tailplane_tip);
  add_wing(builder, tailplane, -1.0f, tailplane_root, tailplane_tip);

  // Fin: tall and swept back, root inside the tail, so "up" is obvious from the side and the front.
  {
    const float root_y = 0.08f, tip_y = 0.60f;
    const float root_back = -0.98f, root_front = -0.62f, tip_back = -1.02f, tip_front = -0.88f;
    const float root_half = 0.015f, tip_half = 0.008f;
    std::array<glm::vec3, 8> c;
    for (int i = 0; i < 8; ++i) {
      const bool top = (i & 2) != 0;
      const float half = top ? tip_half : root_half;
      c[i] = glm::vec3((i & 1) ? half : -half, top ? tip_y : root_y,
                       (i & 4) ? (top ? tip_front : root_front) : (top ? tip_back : root_back));
    }
    builder.box(fin, c);
  }

  // Canopy: a dark, sloped block on top of the front fuselage, narrower and shorter at the top.
  {
    const float bottom_y = 0.10f, top_y = 0.26f;
    const float bottom_back = 0.15f, bottom_front = 0.58f, top_back = 0.22f, top_front = 0.45f;
    const float bottom_half = 0.10f, top_half = 0.05f;
    std::array<glm::vec3, 8> c;
    for (int i = 0; i < 8; ++i) {
      const bool top = (i & 2) != 0;
      const float half = top ? top_half : bottom_half;
      c[i] = glm::vec3((i & 1) ? half : -half, top ? top_y : bottom_y,
                       (i & 4) ? (top ? top_front : bottom_front) : (top ? top_back : bottom_back));
    }
    builder.box(canopy, c);
  }

  return builder.finish(std::move(materials));
}

MeshData make_uv_sphere(std::size_t min_triangles) {
  assert(min_triangles <= kMaxSphereTriangles);
  // smallest s with 4 s (s - 1) >= min_triangles: start from the real root and step up past rounding
  std::size_t stacks =
      static_cast<std::size_t>(std::floor(0.5 + 0.5 * std::sqrt(1.0 + static_cast<double>(min_triangles))));
  if (stacks < 2) stacks = 2;
  while (4 * stacks * (stacks - 1) < min_triangles) ++stacks;
  while (stacks > 2 && 4 * (stacks - 1) * (stacks - 2) >= min_triangles) --stacks;
  const std::size_t slices = 2 * stacks;

  MeshData mesh;
  const std::size_t ring_count = stacks - 1;
  mesh.positions.reserve(2 + ring_count * slices);
  mesh.positions.emplace_back(0.0f, 1.0f, 0.0f);  // north pole: vertex 0
  for (std::size_t j = 1; j < stacks; ++j) {
    const double polar_rad = glm::pi<double>() * static_cast<double>(j) / static_cast<double>(stacks);
    for (std::size_t i = 0; i < slices; ++i) {
      const double azimuth_rad = glm::two_pi<double>() * static_cast<double>(i) / static_cast<double>(slices);
      mesh.positions.emplace_back(static_cast<float>(std::sin(polar_rad) * std::cos(azimuth_rad)),
                                  static_cast<float>(std::cos(polar_rad)),
                                  static_cast<float>(std::sin(polar_rad) * std::sin(azimuth_rad)));
    }
  }
  mesh.positions.emplace_back(0.0f, -1.0f, 0.0f);  // south pole: last vertex
  mesh.normals.reserve(mesh.positions.size());
  // renormalise in float: the double-computed point rounds to a vector a few ulps off unit length
  for (const glm::vec3& p : mesh.positions) mesh.normals.push_back(glm::normalize(p));

  const auto ring_vertex = [&](std::size_t ring, std::size_t i) {
    return static_cast<std::uint32_t>(1 + ring * slices + i % slices);
  };
  const auto south = static_cast<std::uint32_t>(mesh.positions.size() - 1);
  mesh.indices.reserve(3 * 4 * stacks * (stacks - 1));
  // Azimuth runs from +X towards +Z, i.e. clockwise seen from above; so counter-clockwise from outside
  // visits a higher azimuth first on the upper edge of a band.
  for (std::size_t i = 0; i < slices; ++i) {
    mesh.indices.insert(mesh.indices.end(), {0u, ring_vertex(0, i + 1), ring_vertex(0, i)});
  }
  for (std::size_t r = 0; r + 1 < ring_count; ++r) {
    for (std::size_t i = 0; i < slices; ++i) {
      // seen from outside, the higher azimuth is on the left
      const std::uint32_t top_left = ring_vertex(r, i + 1), top_right = ring_vertex(r, i);
      const std::uint32_t bottom_right = ring_vertex(r + 1, i), bottom_left = ring_vertex(r + 1, i + 1);
      mesh.indices.insert(mesh.indices.end(), {top_left, bottom_left, bottom_right, top_left, bottom_right, top_right});
    }
  }
  for (std::size_t i = 0; i < slices; ++i) {
    mesh.indices.insert(mesh.indices.end(),
                        {south, ring_vertex(ring_count - 1, i), ring_vertex(ring_count - 1, i + 1)});
  }

  Material material;
  material.name = "sphere";
  material.base_color_factor = glm::vec4(0.7f, 0.7f, 0.7f, 1.0f);
  material.metallic_factor = 0.0f;  // as write_glb writes it
  material.roughness_factor = 0.6f;
  mesh.materials.push_back(material);
  mesh.submeshes.push_back(Submesh{0, static_cast<std::uint32_t>(mesh.indices.size()), 0});
  mesh.bounds = bounds_of_points(mesh.positions);
  return mesh;
}

MeshData make_torus(float tube_ratio, int segments, int sides, glm::vec4 color) {
  const int n = std::max(segments, 3), m = std::max(sides, 3);
  MeshData mesh;
  mesh.positions.reserve(static_cast<std::size_t>(n * m));
  mesh.normals.reserve(static_cast<std::size_t>(n * m));
  for (int i = 0; i < n; ++i) {
    const double a = glm::two_pi<double>() * i / n;
    const glm::dvec3 radial(std::cos(a), std::sin(a), 0.0);
    for (int j = 0; j < m; ++j) {
      const double b = glm::two_pi<double>() * j / m;
      const glm::dvec3 normal = std::cos(b) * radial + std::sin(b) * glm::dvec3(0.0, 0.0, 1.0);
      mesh.positions.push_back(glm::vec3(radial + static_cast<double>(tube_ratio) * normal));
      mesh.normals.push_back(glm::normalize(glm::vec3(normal)));
    }
  }
  const auto vertex = [&](int i, int j) { return static_cast<std::uint32_t>((i % n) * m + (j % m)); };
  mesh.indices.reserve(static_cast<std::size_t>(6 * n * m));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      // Counter-clockwise seen from outside the tube: along the ring (i) then around the tube (j).
      mesh.indices.insert(mesh.indices.end(), {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j),
                                               vertex(i + 1, j + 1), vertex(i, j + 1)});
  Material material;
  material.name = "ring";
  material.base_color_factor = color;
  mesh.materials.push_back(material);
  mesh.submeshes.push_back(Submesh{0, static_cast<std::uint32_t>(mesh.indices.size()), 0});
  mesh.bounds = bounds_of_points(mesh.positions);
  return mesh;
}

}  // namespace qv
