// mesh_data.h: a model flattened for drawing, the hand-over from gltf/ (which fills it) to render/
// (which uploads it). Positions and normals are in world space (node transforms already applied, winding
// already flipped for negative scale), so the renderer draws it with one model matrix: the trackball's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace qv {

// Decoded texture image, RGBA8, rows top to bottom as glTF stores them.
struct TextureImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
  // OpenGL enums as glTF stores them (glTF uses GL's numbers): 10497 REPEAT, 33071 CLAMP_TO_EDGE,
  // 33648 MIRRORED_REPEAT; filters 9728 NEAREST, 9729 LINEAR, 9987 LINEAR_MIPMAP_LINEAR, ...
  int wrap_s = 10497;
  int wrap_t = 10497;
  int mag_filter = 9729;
  int min_filter = 9987;
};

struct Material {
  std::string name;
  glm::vec4 base_color_factor{1.0f};  // linear RGBA
  int base_color_texture = -1;        // index into MeshData::textures, -1 = none
  bool double_sided = false;
};

// A run of triangles sharing one material: indices[first_index, first_index + index_count).
struct Submesh {
  std::uint32_t first_index = 0;
  std::uint32_t index_count = 0;
  int material = -1;  // index into MeshData::materials, -1 = glTF's default material
};

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 center{0.0f};  // bounding-sphere centre (world units)
  float radius = 0.0f;     // bounding-sphere radius (world units); 0 for an empty model
};

struct MeshData {
  std::vector<glm::vec3> positions;     // world space
  std::vector<glm::vec3> normals;       // world space, unit length; same count as positions
  std::vector<glm::vec4> colors;        // COLOR_0 as linear RGBA; empty when no primitive has one
  std::vector<glm::vec2> texcoords;     // TEXCOORD_0; empty when no primitive has one
  std::vector<std::uint32_t> indices;   // triangle list, counter-clockwise front faces
  std::vector<Submesh> submeshes;
  std::vector<Material> materials;
  std::vector<TextureImage> textures;
  Bounds bounds;

  std::size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace qv
