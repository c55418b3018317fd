#include "render/ui_layer.h"

#include <glad/gl.h>

#include "render/gl_errors.h"

namespace qv {

Expected<void> UiLayer::init() {
  if (Expected<void> built = program_.build("composite"); !built) return built;
  u_layer_ = program_.uniform("u_layer");
  vao_ = make_gl_vertex_array();
  return {};
}

bool UiLayer::begin_update(glm::ivec2 size) {
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_draw_fbo_);
  const bool reallocated = size != size_ || !fbo_;
  if (reallocated) {
    texture_ = make_gl_texture();
    glBindTexture(GL_TEXTURE_2D, texture_.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size.x, size.y, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    fbo_ = make_gl_framebuffer();
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.get());
    glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_.get(), 0);
    size_ = size;
  }
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.get());
  glViewport(0, 0, size_.x, size_.y);
  return reallocated;
}

void UiLayer::clear(const PixelRect& rect) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect.x, rect.y, rect.w, rect.h);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

void UiLayer::end_update() {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previous_draw_fbo_));
  check_gl_errors("after updating the panel layer");
}

void UiLayer::composite(const std::vector<PixelRect>& rects) const {
  if (!texture_ || rects.empty()) return;
  glViewport(0, 0, size_.x, size_.y);
  glUseProgram(program_.id());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_.get());
  glUniform1i(u_layer_, 0);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(vao_.get());
  glEnable(GL_SCISSOR_TEST);
  for (const PixelRect& r : rects) {
    if (r.w <= 0 || r.h <= 0) continue;
    glScissor(r.x, r.y, r.w, r.h);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  check_gl_errors("after laying the panel layer over the frame");
}

}  // namespace qv
