#include "render/mesh_renderer.h"

#include <algorithm>

#include <glad/gl.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "mesh/still_level.h"
#include "render/gl_errors.h"

namespace qv {

Expected<void> MeshRenderer::Program::build(const std::string& defines) {
  if (Expected<void> built = program.build("mesh", {}, defines); !built) return built;
  u_orientation = program.uniform("u_orientation");
  u_pivot = program.uniform("u_pivot");
  u_axis_rotation = program.uniform("u_axis_rotation");
  u_axis_pivot = program.uniform("u_axis_pivot");
  u_axis_use_matrix = program.uniform("u_axis_use_matrix");
  u_axis_matrix = program.uniform("u_axis_matrix");
  u_view = program.uniform("u_view");
  u_projection = program.uniform("u_projection");
  u_eye_world = program.uniform("u_eye_world");
  u_light_dir_world = program.uniform("u_light_dir_world");
  u_point_size = program.uniform("u_point_size");
  u_pbr = program.uniform("u_pbr");
  u_rig_to_world = program.uniform("u_rig_to_world");
  material.init(program);
  return {};
}

void MeshRenderer::Program::set_params(const MeshDrawParams& params) const {
  glUniform4fv(u_orientation, 1, glm::value_ptr(quat_as_xyzw(params.orientation)));
  glUniform3fv(u_pivot, 1, glm::value_ptr(params.pivot));
  glUniform4fv(u_axis_rotation, 1, glm::value_ptr(quat_as_xyzw(params.axis_rotation)));
  glUniform3fv(u_axis_pivot, 1, glm::value_ptr(params.axis_pivot));
  glUniform1i(u_axis_use_matrix, params.axis_as_matrix ? 1 : 0);
  glUniformMatrix4fv(u_axis_matrix, 1, GL_FALSE, glm::value_ptr(params.axis_matrix));
  glUniformMatrix4fv(u_view, 1, GL_FALSE, glm::value_ptr(params.view));
  glUniformMatrix4fv(u_projection, 1, GL_FALSE, glm::value_ptr(params.projection));
  glUniform3fv(u_eye_world, 1, glm::value_ptr(params.eye_world));
  glUniform3fv(u_light_dir_world, 1, glm::value_ptr(params.light_dir_world));
  glUniform1i(u_pbr, params.pbr);  // -1 in a variant: there it is a constant
  glUniformMatrix3fv(u_rig_to_world, 1, GL_FALSE, glm::value_ptr(params.rig_to_world));
  glUniform1f(u_point_size, params.point_size);
}

int MeshRenderer::variant_of(const GpuSubmesh& sub, bool pbr) {
  return (sub.texture ? 1 : 0) | (sub.metallic_roughness_texture ? 2 : 0) | (sub.normal_texture ? 4 : 0) |
         (sub.occlusion_texture ? 8 : 0) | (sub.emissive_texture ? 16 : 0) | (pbr ? 32 : 0);
}

const MeshRenderer::Program& MeshRenderer::variant(int key) const {
  std::unique_ptr<Program>& slot = variants_[std::size_t(key)];
  if (!slot) {
    auto flag = [&](const char* name, int bit) {
      return std::string("#define ") + name + ((key & bit) ? " true\n" : " false\n");
    };
    const std::string defines = "#define QV_VARIANT 1\n" + flag("QV_HAS_TEXTURE", 1) +
                                flag("QV_HAS_METALLIC_ROUGHNESS", 2) + flag("QV_HAS_NORMAL", 4) +
                                flag("QV_HAS_OCCLUSION", 8) + flag("QV_HAS_EMISSIVE", 16) + flag("QV_PBR", 32);
    auto program = std::make_unique<Program>();
    // A variant that does not build (it cannot when the general program did) draws with the general one.
    if (!program->build(defines)) return general();
    slot = std::move(program);
  }
  return *slot;
}

const MeshRenderer::Program& MeshRenderer::general() const {
  if (!general_) {
    general_ = std::make_unique<Program>();
    (void)general_->build("");  // as valid as the variant init() built from the same source
  }
  return *general_;
}

Expected<void> MeshRenderer::init() {
  general_.reset();
  // The variant most models draw with (untextured, PBR), so a shader that does not compile fails here.
  variants_ = {};
  auto common = std::make_unique<Program>();
  if (Expected<void> built = common->build("#define QV_VARIANT 1\n#define QV_HAS_TEXTURE false\n"
                                           "#define QV_HAS_METALLIC_ROUGHNESS false\n#define QV_HAS_NORMAL false\n"
                                           "#define QV_HAS_OCCLUSION false\n#define QV_HAS_EMISSIVE false\n"
                                           "#define QV_PBR true\n");
      !built)
    return built;
  variants_[32] = std::move(common);
  return {};
}

std::size_t MeshRenderer::index_count(const GpuMesh& mesh, int level) {
  std::size_t n = 0;
  if (!mesh.empty())
    for (const GpuSubmesh& sub : mesh.submeshes(level)) n += static_cast<std::size_t>(sub.index_count);
  return n;
}

void MeshRenderer::draw(const GpuMesh& mesh, const MeshDrawParams& params, int level, IndexRange range) const {
  if (mesh.empty() || range.count == 0) return;
  ++draw_serial_;
  // The program for a submesh, with this draw's parameters set once per program.
  auto use = [&](const GpuSubmesh& sub) -> const Program& {
    const Program& p = variant(variant_of(sub, params.pbr));
    glUseProgram(p.program.id());
    if (p.params_serial != draw_serial_) {
      p.set_params(params);
      p.params_serial = draw_serial_;
    }
    return p;
  };

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  if (mesh.has_points()) glEnable(GL_PROGRAM_POINT_SIZE);
  glBindVertexArray(mesh.vertex_array(level));
  // The part of `range` in each submesh, in drawing order; both ends cut down to whole primitives, so the
  // next range starts where this one ended.
  const std::size_t range_end =
      range.count > ~std::size_t(0) - range.first ? ~std::size_t(0) : range.first + range.count;
  const std::size_t index_bytes = mesh.index_type() == GL_UNSIGNED_INT     ? 4
                                  : mesh.index_type() == GL_UNSIGNED_SHORT ? 2
                                                                           : 1;
  std::size_t start = 0;  // the submesh's first index in the draw's order
  auto draw_submesh = [&](const GpuSubmesh& sub) {
    const std::size_t n = static_cast<std::size_t>(sub.index_count);
    const std::size_t per = sub.mode == GL_TRIANGLES ? 3 : sub.mode == GL_LINES ? 2 : 1;
    const auto local = [&](std::size_t at) { return at <= start ? 0 : at >= start + n ? n : (at - start) / per * per; };
    const std::size_t begin = local(range.first), end = local(range_end);
    start += n;
    if (end <= begin) return;
    if (sub.double_sided)
      glDisable(GL_CULL_FACE);
    else
      glEnable(GL_CULL_FACE);
    use(sub).material.apply(sub);
    glDrawElements(sub.mode, static_cast<GLsizei>(end - begin), mesh.index_type(),
                   reinterpret_cast<const void*>(sub.index_byte_offset + begin * index_bytes));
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

glm::mat4 placement_matrix(const MeshDrawParams& params) {
  const glm::mat4 turn = glm::translate(glm::mat4(1.0f), params.pivot) * glm::mat4_cast(params.orientation) *
                         glm::translate(glm::mat4(1.0f), -params.pivot);
  const glm::mat4 demo = params.axis_as_matrix ? params.axis_matrix
                                               : glm::translate(glm::mat4(1.0f), params.axis_pivot) *
                                                     glm::mat4_cast(params.axis_rotation) *
                                                     glm::translate(glm::mat4(1.0f), -params.axis_pivot);
  return demo * turn;
}

int still_level(const GpuMesh& mesh, const MeshDrawParams& params, glm::ivec2 viewport_px) {
  if (mesh.level_count() == 0) return 0;
  StillLevelView view;
  view.full_triangles = mesh.triangle_count();
  view.bounds = mesh.bounds();
  view.model_view = params.view * placement_matrix(params);
  view.projection = params.projection;
  view.viewport_px = viewport_px;
  return choose_still_level(mesh.level_errors(), view);
}

}  // namespace qv
