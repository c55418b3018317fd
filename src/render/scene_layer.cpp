#include "render/scene_layer.h"

#include <cmath>

#include <glad/gl.h>

#include "render/gl_errors.h"

namespace qv {
namespace {

GlRenderbuffer make_storage(GLenum format, glm::ivec2 size, int samples) {
  GlRenderbuffer buffer = make_gl_renderbuffer();
  glBindRenderbuffer(GL_RENDERBUFFER, buffer.get());
  if (samples > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, size.x, size.y);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, size.x, size.y);
  return buffer;
}

GlFramebuffer make_target(GlRenderbuffer& color, GlRenderbuffer& depth, glm::ivec2 size, int samples) {
  color = make_storage(GL_RGBA8, size, samples);
  depth = make_storage(GL_DEPTH_COMPONENT24, size, samples);
  GlFramebuffer fbo = make_gl_framebuffer();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth.get());
  return fbo;
}

}  // namespace

void SceneLayer::allocate(glm::ivec2 size, int samples) {
  // The single-sample layer keeps a depth buffer too: without multisampling the scene is drawn straight
  // into it, and picking reads its depth.
  layer_fbo_ = make_target(layer_color_, layer_depth_, size, 0);
  if (samples > 1) {
    msaa_fbo_ = make_target(msaa_color_, msaa_depth_, size, samples);
  } else {
    msaa_fbo_.reset();
    msaa_color_.reset();
    msaa_depth_.reset();
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  size_ = size;
  samples_ = samples;
  ++allocations_;
}

void SceneLayer::begin(glm::ivec2 size, int samples) {
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_draw_fbo_);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous_read_fbo_);
  samples = samples > 1 ? samples : 0;
  if (size != size_ || samples != samples_ || !layer_fbo_) allocate(size, samples);
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_.get() : layer_fbo_.get());
  valid_ = false;
}

void SceneLayer::prepare(glm::ivec2 size, int samples) {
  begin(size, samples);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  end();
  valid_ = false;
}

void SceneLayer::end() {
  glDisable(GL_SCISSOR_TEST);
  if (samples_ > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, layer_fbo_.get());
    glBlitFramebuffer(0, 0, size_.x, size_.y, 0, 0, size_.x, size_.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previous_draw_fbo_));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous_read_fbo_));
  valid_ = true;
  check_gl_errors("after drawing the scene layer");
}

void SceneLayer::suspend() {
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previous_draw_fbo_));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previous_read_fbo_));
}

void SceneLayer::resume() {
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_draw_fbo_);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous_read_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msaa_fbo_.get() : layer_fbo_.get());
}

void SceneLayer::present(glm::ivec2 output_size, const PixelRect& region) const {
  if (!valid_ || output_size.x <= 0 || output_size.y <= 0 || region.w <= 0 || region.h <= 0) return;
  GLint read_fbo = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fbo);
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, layer_fbo_.get());
  if (size_ == output_size) {
    glBlitFramebuffer(region.x, region.y, region.x + region.w, region.y + region.h, region.x, region.y,
                      region.x + region.w, region.y + region.h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  } else {
    // The layer's texels behind the region (fractional edges are fine for a linear stretch).
    const float sx = float(size_.x) / float(output_size.x), sy = float(size_.y) / float(output_size.y);
    glBlitFramebuffer(int(std::floor(region.x * sx)), int(std::floor(region.y * sy)),
                      int(std::ceil((region.x + region.w) * sx)), int(std::ceil((region.y + region.h) * sy)), region.x,
                      region.y, region.x + region.w, region.y + region.h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_fbo));
}

}  // namespace qv
