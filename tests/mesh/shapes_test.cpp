// Tests of mesh/shapes.h: the default aircraft (closed, outward, flat-shaded, oriented as documented)
// and the benchmark sphere (triangle counts, closedness, smooth outward normals).
#include "mesh/shapes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "mesh_properties.h"

namespace qv {
namespace {

int material_named(const MeshData& mesh, const std::string& name) {
  for (std::size_t m = 0; m < mesh.materials.size(); ++m) {
    if (mesh.materials[m].name == name) return static_cast<int>(m);
  }
  return -1;
}

// Material of the triangle holding index position i.
int material_of_index(const MeshData& mesh, std::size_t i) {
  for (const Submesh& s : mesh.submeshes) {
    if (i >= s.first_index && i < s.first_index + s.index_count) return s.material;
  }
  return -2;
}

glm::vec3 centroid_of(const MeshData& mesh, const std::string& material_name) {
  const int material = material_named(mesh, material_name);
  glm::dvec3 sum(0.0);
  std::size_t count = 0;
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (material_of_index(mesh, i) != material) continue;
    sum += glm::dvec3(mesh.positions[mesh.indices[i]]);
    ++count;
  }
  EXPECT_GT(count, 0u) << material_name;
  return glm::vec3(sum / static_cast<double>(count ? count : 1));
}

// The index position whose vertex is farthest along `direction`.
std::size_t extreme_index(const MeshData& mesh, glm::vec3 direction) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < mesh.indices.size(); ++i) {
    if (glm::dot(mesh.positions[mesh.indices[i]], direction) >
        glm::dot(mesh.positions[mesh.indices[best]], direction)) {
      best = i;
    }
  }
  return best;
}

// --- Aircraft ---

TEST(Aircraft, HasAFewHundredToAFewThousandTriangles) {
  const MeshData mesh = make_aircraft();
  EXPECT_GE(mesh.triangle_count(), 200u);
  EXPECT_LE(mesh.triangle_count(), 5000u);
  EXPECT_EQ(mesh.indices.size() % 3, 0u);
  EXPECT_EQ(mesh.normals.size(), mesh.positions.size());
  for (std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.positions.size());
}

TEST(Aircraft, SubmeshesTileTheIndicesOnceEachInMaterialOrder) {
  const MeshData mesh = make_aircraft();
  ASSERT_EQ(mesh.materials.size(), std::size(kAircraftMaterialNames));
  ASSERT_EQ(mesh.submeshes.size(), mesh.materials.size());
  std::uint32_t next = 0;
  for (std::size_t s = 0; s < mesh.submeshes.size(); ++s) {
    EXPECT_EQ(mesh.submeshes[s].first_index, next);
    EXPECT_EQ(mesh.submeshes[s].material, static_cast<int>(s));
    EXPECT_EQ(mesh.materials[s].name, kAircraftMaterialNames[s]);
    EXPECT_GT(mesh.submeshes[s].index_count, 0u);
    next += mesh.submeshes[s].index_count;
  }
  EXPECT_EQ(next, mesh.indices.size());
}

TEST(Aircraft, FlatNormalsAreUnitAndAgreeWithTheWinding) {
  const MeshData mesh = make_aircraft();
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const glm::vec3 face = glm::normalize(test::winding_normal(mesh, t));
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 n = mesh.normals[mesh.indices[3 * t + k]];
      EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f) << "triangle " << t;
      EXPECT_GT(glm::dot(n, face), 0.99999f) << "triangle " << t;
    }
  }
}

TEST(Aircraft, IsSevenClosedPartsEachWithPositiveVolume) {
  // fuselage + nose, two wings, two tailplanes, fin, canopy. A part wound inside out has negative volume.
  const test::Parts parts = test::closed_parts(make_aircraft());
  EXPECT_TRUE(parts.closed);
  ASSERT_EQ(parts.signed_volumes.size(), 7u);
  for (double volume : parts.signed_volumes) EXPECT_GT(volume, 0.0);
}

TEST(Aircraft, NosePointsToPlusZAndIsMagenta) {
  const MeshData mesh = make_aircraft();
  const std::size_t front = extreme_index(mesh, {0, 0, 1});
  EXPECT_EQ(material_of_index(mesh, front), material_named(mesh, "nose"));
  EXPECT_FLOAT_EQ(mesh.positions[mesh.indices[front]].z, 1.0f);  // 2 m long, nose tip at z = +1
  EXPECT_NEAR(mesh.positions[mesh.indices[front]].x, 0.0f, 1e-6f);
  const glm::vec4 magenta = mesh.materials[material_named(mesh, "nose")].base_color_factor;
  EXPECT_GT(magenta.r, 4.0f * magenta.g);
  EXPECT_GT(magenta.b, 4.0f * magenta.g);
}

TEST(Aircraft, FinIsTheTopAndYellowAtTheRear) {
  const MeshData mesh = make_aircraft();
  const std::size_t top = extreme_index(mesh, {0, 1, 0});
  EXPECT_EQ(material_of_index(mesh, top), material_named(mesh, "fin"));
  EXPECT_LT(centroid_of(mesh, "fin").z, -0.5f);
  const glm::vec4 yellow = mesh.materials[material_named(mesh, "fin")].base_color_factor;
  EXPECT_GT(yellow.r, 0.5f);
  EXPECT_GT(yellow.g, 0.5f);
  EXPECT_LT(yellow.b, 0.2f);
}

TEST(Aircraft, PortWingIsMagentaOnPlusXAndStarboardTurquoiseOnMinusX) {
  // Facing +Z with +Y up in a right-handed frame, +X is on the left: port.
  const glm::vec3 forward(0, 0, 1), up(0, 1, 0);
  const glm::vec3 right = glm::cross(forward, up);
  ASSERT_EQ(right, glm::vec3(-1, 0, 0));
  const MeshData mesh = make_aircraft();
  EXPECT_LT(glm::dot(centroid_of(mesh, "port_wing"), right), -0.4f);
  EXPECT_GT(glm::dot(centroid_of(mesh, "starboard_wing"), right), 0.4f);
  const glm::vec4 port = mesh.materials[material_named(mesh, "port_wing")].base_color_factor;
  const glm::vec4 starboard = mesh.materials[material_named(mesh, "starboard_wing")].base_color_factor;
  EXPECT_GT(port.r, 4.0f * port.g);
  EXPECT_GT(starboard.b, 4.0f * starboard.r);
  EXPECT_GT(starboard.g, 4.0f * starboard.r);
  // the extremes across the span are the wing tips: 2 m wingspan
  EXPECT_EQ(material_of_index(mesh, extreme_index(mesh, {1, 0, 0})), material_named(mesh, "port_wing"));
  EXPECT_EQ(material_of_index(mesh, extreme_index(mesh, {-1, 0, 0})), material_named(mesh, "starboard_wing"));
  EXPECT_FLOAT_EQ(mesh.bounds.max.x, 1.0f);
  EXPECT_FLOAT_EQ(mesh.bounds.min.x, -1.0f);
}

TEST(Aircraft, CanopyIsOnTopAtTheFrontAndBellyFacesDown) {
  const MeshData mesh = make_aircraft();
  const glm::vec3 canopy = centroid_of(mesh, "canopy");
  EXPECT_GT(canopy.y, 0.1f);
  EXPECT_GT(canopy.z, 0.2f);
  const int belly = material_named(mesh, "belly");
  const int body = material_named(mesh, "body");
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    const int material = material_of_index(mesh, i);
    if (material == belly) {
      EXPECT_LT(mesh.normals[mesh.indices[i]].y, 0.0f);
    }
    // the white body never covers the underside, so a view from below is never mistaken for one from above
    if (material == body) {
      EXPECT_GT(mesh.normals[mesh.indices[i]].y, -0.5f);
    }
  }
}

// HSV of a linear colour's sRGB encoding (the textbook formulas): hue in degrees, saturation, value.
glm::vec3 srgb_hsv(glm::vec3 linear) {
  const auto encode = [](float c) { return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1 / 2.4f) - 0.055f; };
  const glm::vec3 c(encode(linear.r), encode(linear.g), encode(linear.b));
  const float hi = std::max({c.r, c.g, c.b}), lo = std::min({c.r, c.g, c.b}), d = hi - lo;
  if (!(d > 0.0f)) return {0.0f, 0.0f, hi};
  float h = hi == c.r   ? 60.0f * std::fmod((c.g - c.b) / d, 6.0f)
            : hi == c.g ? 60.0f * ((c.b - c.r) / d + 2.0f)
                        : 60.0f * ((c.r - c.g) / d + 4.0f);
  if (h < 0.0f) h += 360.0f;
  return {h, d / hi, hi};
}

// The axes are drawn x red, y green, z blue (sRGB hues 0, 120 and about 220 degrees). No saturated part of
// the aircraft lies within 40 degrees of those hues, so none reads as an axis; the dark and grey parts
// (sRGB value or saturation under 0.35) are no colour to mistake.
TEST(Aircraft, NoPartHasAnAxisColour) {
  const MeshData mesh = make_aircraft();
  for (const Material& m : mesh.materials) {
    const glm::vec3 hs = srgb_hsv(glm::vec3(m.base_color_factor));
    if (hs.y < 0.35f || hs.z < 0.35f) continue;
    for (float axis_hue : {0.0f, 120.0f, 220.0f}) {
      const float apart = std::min(std::fabs(hs.x - axis_hue), 360.0f - std::fabs(hs.x - axis_hue));
      EXPECT_GT(apart, 40.0f) << m.name << " hue " << hs.x << " near the axis hue " << axis_hue;
    }
  }
}

TEST(Aircraft, EveryVisiblePartColourDiffersFromItsMirrorAndTheBody) {
  const MeshData mesh = make_aircraft();
  const auto colour = [&](const char* name) { return mesh.materials[material_named(mesh, name)].base_color_factor; };
  EXPECT_GT(glm::distance(colour("port_wing"), colour("starboard_wing")), 0.5f);
  EXPECT_GT(glm::distance(colour("body"), colour("belly")), 0.5f);
  EXPECT_GT(glm::distance(colour("body"), colour("canopy")), 0.5f);
  for (const Material& m : mesh.materials) {
    EXPECT_EQ(m.base_color_factor.a, 1.0f) << m.name;
    EXPECT_EQ(m.base_color_texture, -1) << m.name;
  }
}

TEST(Aircraft, BoundsContainEveryVertexAndAreExtreme) {
  const MeshData mesh = make_aircraft();
  glm::vec3 low(std::numeric_limits<float>::max()), high(-std::numeric_limits<float>::max());
  for (const glm::vec3& p : mesh.positions) {
    low = glm::min(low, p);
    high = glm::max(high, p);
    EXPECT_LE(glm::distance(p, mesh.bounds.center), mesh.bounds.radius);
  }
  EXPECT_EQ(mesh.bounds.min, low);
  EXPECT_EQ(mesh.bounds.max, high);
}

TEST(Aircraft, IsDeterministic) {
  const MeshData a = make_aircraft(), b = make_aircraft();
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(0, std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(glm::vec3)));
  EXPECT_EQ(a.indices, b.indices);
}

// --- UV sphere ---

// From the documented layout: s stacks give 4·s·(s − 1) triangles.
std::size_t stacks_for(std::size_t triangles) {
  const std::size_t s = static_cast<std::size_t>(std::llround((1.0 + std::sqrt(1.0 + triangles)) / 2.0));
  EXPECT_EQ(4 * s * (s - 1), triangles);
  return s;
}

TEST(UvSphere, GivesAtLeastTheRequestedTrianglesAndNoMoreThanNeeded) {
  for (std::size_t requested : {0u, 1u, 8u, 9u, 10'000u, 100'000u, 1'000'000u}) {
    const MeshData mesh = make_uv_sphere(requested);
    const std::size_t triangles = mesh.triangle_count();
    EXPECT_GE(triangles, requested);
    const std::size_t s = stacks_for(triangles);
    if (s > 2) {
      EXPECT_LT(4 * (s - 1) * (s - 2), requested) << "one stack fewer would have been enough";
    }
    // vertices: two poles and s − 1 rings of 2s
    EXPECT_EQ(mesh.positions.size(), 2 + (s - 1) * 2 * s);
    if (requested >= 100'000) {
      EXPECT_LT(triangles, requested * 1.01);
    }
  }
}

TEST(UvSphere, IsOneClosedOutwardPartJustInsideTheUnitSphere) {
  for (std::size_t requested : {8u, 10'000u}) {
    const MeshData mesh = make_uv_sphere(requested);
    const test::Parts parts = test::closed_parts(mesh);
    EXPECT_TRUE(parts.closed);
    ASSERT_EQ(parts.signed_volumes.size(), 1u);
    // an inscribed polyhedron has less volume than the sphere; an octahedron (s = 2) has 4/3
    const double sphere_volume = 4.0 / 3.0 * glm::pi<double>();
    EXPECT_LT(parts.signed_volumes[0], sphere_volume);
    EXPECT_GT(parts.signed_volumes[0], requested == 8 ? 4.0 / 3.0 - 1e-6 : 0.995 * sphere_volume);
  }
}

TEST(UvSphere, NormalsAreUnitRadialAndWindingFacesOut) {
  const MeshData mesh = make_uv_sphere(10'000);
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    EXPECT_NEAR(glm::length(mesh.normals[v]), 1.0f, 1e-6f);
    EXPECT_GT(glm::dot(mesh.normals[v], mesh.positions[v]), 0.99999f);
  }
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const glm::vec3 centroid = (test::corner(mesh, t, 0) + test::corner(mesh, t, 1) + test::corner(mesh, t, 2)) / 3.0f;
    EXPECT_GT(glm::dot(test::winding_normal(mesh, t), centroid), 0.0f) << "triangle " << t;
  }
}

TEST(UvSphere, OneSubmeshOverAllIndicesAndUnitBounds) {
  const MeshData mesh = make_uv_sphere(1000);
  ASSERT_EQ(mesh.submeshes.size(), 1u);
  EXPECT_EQ(mesh.submeshes[0].first_index, 0u);
  EXPECT_EQ(mesh.submeshes[0].index_count, mesh.indices.size());
  ASSERT_EQ(mesh.materials.size(), 1u);
  EXPECT_EQ(mesh.bounds.max.y, 1.0f);
  EXPECT_EQ(mesh.bounds.min.y, -1.0f);
  EXPECT_NEAR(mesh.bounds.radius, 1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(mesh.bounds.center), 0.0f, 1e-6f);
}

}  // namespace
}  // namespace qv
