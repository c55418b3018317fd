#include "render/mesh_renderer.h"

#include <algorithm>

#include <glad/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include "render/gl_errors.h"

namespace qv {

Expected<void> MeshRenderer::init() {
  if (Expected<void> built = program_.build("mesh"); !built) return built;
  u_orientation_ = program_.uniform("u_orientation");
  u_pivot_ = program_.uniform("u_pivot");
  u_axis_rotation_ = program_.uniform("u_axis_rotation");
  u_axis_pivot_ = program_.uniform("u_axis_pivot");
  u_axis_use_matrix_ = program_.uniform("u_axis_use_matrix");
  u_axis_matrix_ = program_.uniform("u_axis_matrix");
  u_view_ = program_.uniform("u_view");
  u_projection_ = program_.uniform("u_projection");
  u_eye_world_ = program_.uniform("u_eye_world");
  u_light_dir_world_ = program_.uniform("u_light_dir_world");
  u_point_size_ = program_.uniform("u_point_size");
  u_pbr_ = program_.uniform("u_pbr");
  u_rig_to_world_ = program_.uniform("u_rig_to_world");
  material_.init(program_);
  return {};
}

void MeshRenderer::draw(const GpuMesh& mesh, const MeshDrawParams& params, int level) const {
  if (mesh.empty()) return;
  glUseProgram(program_.id());
  glUniform4fv(u_orientation_, 1, glm::value_ptr(quat_as_xyzw(params.orientation)));
  glUniform3fv(u_pivot_, 1, glm::value_ptr(params.pivot));
  glUniform4fv(u_axis_rotation_, 1, glm::value_ptr(quat_as_xyzw(params.axis_rotation)));
  glUniform3fv(u_axis_pivot_, 1, glm::value_ptr(params.axis_pivot));
  glUniform1i(u_axis_use_matrix_, params.axis_as_matrix ? 1 : 0);
  glUniformMatrix4fv(u_axis_matrix_, 1, GL_FALSE, glm::value_ptr(params.axis_matrix));
  glUniformMatrix4fv(u_view_, 1, GL_FALSE, glm::value_ptr(params.view));
  glUniformMatrix4fv(u_projection_, 1, GL_FALSE, glm::value_ptr(params.projection));
  glUniform3fv(u_eye_world_, 1, glm::value_ptr(params.eye_world));
  glUniform3fv(u_light_dir_world_, 1, glm::value_ptr(params.light_dir_world));
  glUniform1i(u_pbr_, params.pbr);
  glUniformMatrix3fv(u_rig_to_world_, 1, GL_FALSE, glm::value_ptr(params.rig_to_world));

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  glUniform1f(u_point_size_, params.point_size);
  if (mesh.has_points()) glEnable(GL_PROGRAM_POINT_SIZE);
  glBindVertexArray(mesh.vertex_array(level));
  auto draw_submesh = [&](const GpuSubmesh& sub) {
    if (sub.double_sided)
      glDisable(GL_CULL_FACE);
    else
      glEnable(GL_CULL_FACE);
    material_.apply(sub);
    glDrawElements(sub.mode, static_cast<GLsizei>(sub.index_count), mesh.index_type(),
                   reinterpret_cast<const void*>(sub.index_byte_offset));
  };
  blend_order_.clear();
  const std::vector<GpuSubmesh>& subs = mesh.submeshes(level);
  for (std::size_t i = 0; i < subs.size(); ++i) {
    if (subs[i].alpha_mode != AlphaMode::blend) {
      draw_submesh(subs[i]);
      continue;
    }
    // The centre where the vertex shader puts it: turned about the pivot, then the demo's turn.
    glm::vec3 p = params.pivot + params.orientation * (subs[i].centre - params.pivot);
    p = params.axis_as_matrix ? glm::vec3(params.axis_matrix * glm::vec4(p, 1.0f))
                              : params.axis_pivot + params.axis_rotation * (p - params.axis_pivot);
    blend_order_.emplace_back((params.view * glm::vec4(p, 1.0f)).z, int(i));
  }
  if (!blend_order_.empty()) {
    std::sort(blend_order_.begin(), blend_order_.end());  // most negative view z (farthest) first
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (const auto& entry : blend_order_) draw_submesh(subs[std::size_t(entry.second)]);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  glDisable(GL_PROGRAM_POINT_SIZE);
  check_gl_errors("after MeshRenderer::draw");
}

}  // namespace qv
