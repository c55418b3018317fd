// gpu_mesh.h: a MeshData uploaded once: one buffer per attribute straight from MeshData's arrays (no
// interleaving copy), one index buffer (triangles, then line segments, then points; 16-bit when the
// vertex count allows), one GL texture per image.
// Attributes a model lacks (COLOR_0, TEXCOORD_0) are constant vertex attributes, not buffers.
// Move-only: it owns its GL objects (gl_object.h) and frees them when it dies or is replaced.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/mesh_data.h"
#include "render/gl_object.h"

namespace qv {

struct GpuSubmesh {
  unsigned mode = 0x0004;  // GL_TRIANGLES, GL_LINES (0x0001) or GL_POINTS (0x0000)
  int index_count = 0;
  std::size_t index_byte_offset = 0;
  glm::vec4 base_color_factor{1.0f};
  unsigned texture = 0;                  // a name GpuMesh owns; 0 = untextured
  glm::mat3 base_color_transform{1.0f};  // KHR_texture_transform of the base-colour texture
  bool double_sided = false;
  // The rest of the metallic-roughness material (mesh_data.h's Material), for the PBR shading.
  float metallic = 1.0f, roughness = 1.0f;
  unsigned metallic_roughness_texture = 0, normal_texture = 0, occlusion_texture = 0, emissive_texture = 0;
  glm::mat3 metallic_roughness_transform{1.0f}, normal_transform{1.0f}, occlusion_transform{1.0f},
      emissive_transform{1.0f};
  float normal_scale = 1.0f, occlusion_strength = 1.0f;
  glm::vec3 emissive{0.0f};
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha_cutoff = 0.5f;
  bool unlit = false;
  glm::vec3 centre{0.0f};  // of its vertices' bounds: BLEND submeshes are drawn far to near by it
};

class GpuMesh {
 public:
  // Replaces any previous upload (its GL objects are freed). Needs a current GL 3.3 context.
  void upload(const MeshData& mesh);
  // A simplified version of the triangles (mesh/mesh_lod.h): `indices` into the same vertices, one
  // submesh per MeshData triangle submesh, in order. It gets its own index buffer and vertex array over
  // the same vertex buffers; the lines and points stay as they are. Levels are numbered from 1.
  // `error_of_radius` is LodLevel::error: how far the level may lie from the full mesh, a fraction of the
  // bounding radius.
  void add_level(const std::vector<std::uint32_t>& indices, const std::vector<Submesh>& submeshes,
                 float error_of_radius);
  int level_count() const { return static_cast<int>(levels_.size()); }
  // The uploaded mesh's bounds (MeshData::bounds) and each level's error in its units, finest first.
  const Bounds& bounds() const { return bounds_; }
  const std::vector<float>& level_errors() const { return level_errors_; }

  bool empty() const { return submeshes_.empty(); }
  // Level 0 is the full mesh; a level past the last is the coarsest there is.
  unsigned vertex_array(int level = 0) const { return level > 0 ? pick(level).vao.get() : vao_.get(); }
  unsigned index_type() const { return index_type_; }  // GL_UNSIGNED_SHORT or GL_UNSIGNED_INT
  const std::vector<GpuSubmesh>& submeshes(int level = 0) const {
    return level > 0 ? pick(level).submeshes : submeshes_;
  }
  std::size_t vertex_count() const { return vertex_count_; }
  std::size_t triangle_count(int level = 0) const { return level > 0 ? pick(level).triangles : triangle_count_; }
  bool has_points() const { return has_points_; }

 private:
  struct Level {
    GlVertexArray vao;
    GlBuffer indices;
    std::vector<GpuSubmesh> submeshes;
    std::size_t triangles = 0;
  };
  const Level& pick(int level) const { return levels_[std::size_t(std::min(level, level_count())) - 1]; }
  void bind_attributes() const;

  GlVertexArray vao_;
  std::vector<GlBuffer> buffers_;
  // What a level's vertex array repeats: each attribute's location, buffer and size; the constant
  // values of the ones without a buffer are vertex-array independent.
  struct Attribute {
    unsigned location, buffer;
    int components;
  };
  std::vector<Attribute> attributes_;
  std::vector<GpuSubmesh> triangle_materials_;                // one per MeshData triangle submesh, empty ones included
  std::size_t tail_index_offset_ = 0, tail_index_count_ = 0;  // lines and points in the index buffer
  std::vector<GpuSubmesh> tail_submeshes_;
  std::vector<Level> levels_;
  std::vector<GlTexture> textures_;  // one per image; empty for an image without pixels
  std::vector<GpuSubmesh> submeshes_;
  unsigned index_type_ = 0;
  std::size_t vertex_count_ = 0;
  std::size_t triangle_count_ = 0;
  Bounds bounds_;
  std::vector<float> level_errors_;  // mesh units
  bool has_points_ = false;
};

}  // namespace qv
