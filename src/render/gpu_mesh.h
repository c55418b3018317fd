// gpu_mesh.h: a MeshData uploaded once: one buffer per attribute straight from MeshData's arrays (no
// interleaving copy), 16-bit indices when the vertex count allows, one GL texture per image.
// Attributes a model lacks (COLOR_0, TEXCOORD_0) are constant vertex attributes, not buffers.
#pragma once

#include <string>
#include <vector>

#include <glad/gl.h>

#include "mesh/mesh_data.h"

namespace qv {

struct GpuSubmesh {
  GLsizei index_count = 0;
  std::size_t index_byte_offset = 0;
  glm::vec4 base_color_factor{1.0f};
  GLuint texture = 0;  // 0 = untextured
  bool double_sided = false;
};

class GpuMesh {
 public:
  GpuMesh() = default;
  ~GpuMesh() { release(); }
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  // Replaces any previous upload. Needs a current GL 3.3 context.
  void upload(const MeshData& mesh);
  void release();

  bool empty() const { return submeshes_.empty(); }
  GLuint vertex_array() const { return vao_; }
  GLenum index_type() const { return index_type_; }
  const std::vector<GpuSubmesh>& submeshes() const { return submeshes_; }
  std::size_t vertex_count() const { return vertex_count_; }
  std::size_t triangle_count() const { return triangle_count_; }

 private:
  GLuint vao_ = 0;
  std::vector<GLuint> buffers_;
  std::vector<GLuint> textures_;
  std::vector<GpuSubmesh> submeshes_;
  GLenum index_type_ = GL_UNSIGNED_INT;
  std::size_t vertex_count_ = 0;
  std::size_t triangle_count_ = 0;
};

}  // namespace qv
