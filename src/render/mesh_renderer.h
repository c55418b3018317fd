// mesh_renderer.h: draws a GpuMesh with shaders/mesh.{vert,frag}. The model's rotation is not a matrix
// here: orientation quaternions and pivots go to the vertex shader as uniforms (see mesh.vert); only the
// arbitrary-axis demo's rotation may come as a matrix.
#pragma once

#include <array>
#include <memory>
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

// A part of a draw: the indices [first, first + count) of the draw's own order (OPAQUE and MASK submeshes
// in order, then BLEND ones far to near), cut at whole primitives, so consecutive ranges draw the whole
// mesh exactly once (a still frame drawn in pieces).
struct IndexRange {
  std::size_t first = 0;
  std::size_t count = static_cast<std::size_t>(-1);
};

class MeshRenderer {
 public:
  Expected<void> init();
  // Draws into the bound framebuffer with depth test on and back faces culled for single-sided materials:
  // OPAQUE and MASK submeshes first, then BLEND ones far to near by their centres, blended over them
  // without writing depth.
  // `level` > 0 draws a simplified level of the mesh (GpuMesh::add_level), the coarsest past the last.
  void draw(const GpuMesh& mesh, const MeshDrawParams& params, int level = 0, IndexRange range = {}) const;
  // The indices a whole draw of `level` covers (the end of its last IndexRange).
  static std::size_t index_count(const GpuMesh& mesh, int level = 0);
  // The program with every feature a uniform (mesh.frag without QV_VARIANT), built when first asked for:
  // nothing draws with it unless a variant fails to build.
  const ShaderProgram& program() const { return general().program; }

 private:
  // One linked mesh.vert + mesh.frag with its uniform locations.
  struct Program {
    ShaderProgram program;
    int u_orientation = -1, u_pivot = -1, u_axis_rotation = -1, u_axis_pivot = -1;
    int u_axis_use_matrix = -1, u_axis_matrix = -1;
    int u_view = -1, u_projection = -1, u_eye_world = -1, u_light_dir_world = -1;
    int u_point_size = -1, u_pbr = -1, u_rig_to_world = -1;
    MaterialUniforms material;
    mutable long long params_serial = -1;  // the draw whose parameters it holds
    Expected<void> build(const std::string& defines);
    void set_params(const MeshDrawParams& params) const;
  };
  // A variant per kind of material: which textures it has, PBR or flat (mesh.frag's QV_* constants),
  // compiled when first drawn. Bits: base colour, metallic-roughness, normal, occlusion, emissive, PBR.
  static constexpr int kVariants = 64;
  static int variant_of(const GpuSubmesh& sub, bool pbr);
  const Program& variant(int key) const;
  const Program& general() const;

  mutable std::unique_ptr<Program> general_;
  mutable std::array<std::unique_ptr<Program>, kVariants> variants_;
  mutable long long draw_serial_ = 0;
  mutable std::vector<std::pair<float, int>> blend_order_;  // reused: a frame allocates nothing
};

// Where mesh.vert puts the mesh, as one matrix: the orientation about the pivot, then the demo's turn.
glm::mat4 placement_matrix(const MeshDrawParams& params);

// The level a still frame draws (mesh/still_level.h): the coarsest whose error stays below half a pixel
// in a viewport of `viewport_px` framebuffer pixels, 0 (the full mesh) when none does.
int still_level(const GpuMesh& mesh, const MeshDrawParams& params, glm::ivec2 viewport_px);

// glm::quat as the shader's vec4 (x, y, z, w).
inline glm::vec4 quat_as_xyzw(const glm::quat& q) { return {q.x, q.y, q.z, q.w}; }

}  // namespace qv
