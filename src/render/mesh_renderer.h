// mesh_renderer.h: draws a GpuMesh with shaders/mesh.{vert,frag}. The model's rotation is not a matrix
// here: orientation quaternions and pivots go to the vertex shader as uniforms (see mesh.vert); only the
// arbitrary-axis demo's rotation may come as a matrix.
#pragma once

#include <string>
#include <vector>

#include <glm/mat3x3.hpp>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "render/gpu_mesh.h"
#include "render/material_uniforms.h"
#include "render/shader_program.h"

namespace qv {

struct MeshDrawParams {
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};    // unit; applied about `pivot`
  glm::vec3 pivot{0.0f};                            // world units
  glm::quat axis_rotation{1.0f, 0.0f, 0.0f, 0.0f};  // unit; applied after, about `axis_pivot`
  glm::vec3 axis_pivot{0.0f};
  bool axis_as_matrix = false;  // the second rotation as axis_matrix instead
  glm::mat4 axis_matrix{1.0f};  // a rigid motion, column vectors (v' = M v)
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 eye_world{0.0f, 0.0f, 1.0f};
  glm::vec3 light_dir_world{0.0f, 0.0f, 1.0f};  // unit, towards the light
  float point_size = 4.0f;                      // pixels, for POINTS primitives
  bool pbr = true;               // metallic-roughness under the studio rig; false: the flat teaching shading
  glm::mat3 rig_to_world{1.0f};  // the camera's axes in world (the rig and environment turn with it)
};

class MeshRenderer {
 public:
  Expected<void> init();
  // Draws into the bound framebuffer with depth test on and back faces culled for single-sided materials:
  // OPAQUE and MASK submeshes first, then BLEND ones far to near by their centres, blended over them
  // without writing depth.
  // `level` > 0 draws a simplified level of the mesh (GpuMesh::add_level), the coarsest past the last.
  void draw(const GpuMesh& mesh, const MeshDrawParams& params, int level = 0) const;
  const ShaderProgram& program() const { return program_; }

 private:
  ShaderProgram program_;
  int u_orientation_ = -1, u_pivot_ = -1, u_axis_rotation_ = -1, u_axis_pivot_ = -1;
  int u_axis_use_matrix_ = -1, u_axis_matrix_ = -1;
  int u_view_ = -1, u_projection_ = -1, u_eye_world_ = -1, u_light_dir_world_ = -1;
  int u_point_size_ = -1, u_pbr_ = -1, u_rig_to_world_ = -1;
  MaterialUniforms material_;
  mutable std::vector<std::pair<float, int>> blend_order_;  // reused: a frame allocates nothing
};

// glm::quat as the shader's vec4 (x, y, z, w).
inline glm::vec4 quat_as_xyzw(const glm::quat& q) { return {q.x, q.y, q.z, q.w}; }

}  // namespace qv
