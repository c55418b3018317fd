#include "render/line_renderer.h"

#include <cstddef>

#include <glm/gtc/type_ptr.hpp>

namespace qv {

bool LineRenderer::init(std::string* error) {
  if (!program_.build("overlay", error)) return false;
  u_transform_ = program_.uniform("u_transform");
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                        reinterpret_cast<const void*>(offsetof(LineVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                        reinterpret_cast<const void*>(offsetof(LineVertex, color)));
  glBindVertexArray(0);
  return true;
}

void LineRenderer::release() {
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  vbo_ = vao_ = 0;
  capacity_ = 0;
  program_ = ShaderProgram();
}

void LineRenderer::draw(const LineBatch& batch, const glm::mat4& transform, bool depth_test, float width_px) {
  if (batch.vertices.empty() || !vao_) return;
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  std::size_t bytes = batch.vertices.size() * sizeof(LineVertex);
  if (bytes > capacity_) {
    capacity_ = bytes * 2;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_), nullptr, GL_DYNAMIC_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), batch.vertices.data());
  glUseProgram(program_.id());
  glUniformMatrix4fv(u_transform_, 1, GL_FALSE, glm::value_ptr(transform));
  if (depth_test)
    glEnable(GL_DEPTH_TEST);
  else
    glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glLineWidth(width_px);  // core profile allows widths > 1 only where the driver does (llvmpipe does)
  glBindVertexArray(vao_);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(batch.vertices.size()));
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glLineWidth(1.0f);
}

}  // namespace qv
