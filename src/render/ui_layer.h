// ui_layer.h: the panels drawn once into a texture and laid over every frame until they change. The
// texture holds premultiplied colour: a UI drawn with (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) for colour and
// (ONE, ONE_MINUS_SRC_ALPHA) for alpha over transparent black — Dear ImGui's blending — leaves exactly
// that, so laying it over with (ONE, ONE_MINUS_SRC_ALPHA) gives the picture drawing it directly gives,
// up to 8-bit rounding.
#pragma once

#include <vector>

#include <glm/vec2.hpp>

#include "error/error.h"
#include "render/draw_region.h"
#include "render/gl_object.h"
#include "render/shader_program.h"

namespace qv {

class UiLayer {
 public:
  Expected<void> init();
  // Binds the layer's framebuffer of `size` pixels to draw into (reallocated, and then wholly stale, when
  // the size changes: returns true). Rectangles to redraw are cleared with clear().
  bool begin_update(glm::ivec2 size);
  // Clears `rect` (framebuffer pixels, GL's origin) to transparent black.
  void clear(const PixelRect& rect);
  // Binds the framebuffer that was bound before begin_update.
  void end_update();
  // Lays the layer over the bound framebuffer inside each rectangle (GL's origin; scissor left off).
  void composite(const std::vector<PixelRect>& rects) const;
  glm::ivec2 size() const { return size_; }

 private:
  ShaderProgram program_;
  int u_layer_ = -1;
  GlVertexArray vao_;  // empty: the core profile needs one bound to draw
  GlFramebuffer fbo_;
  GlTexture texture_;
  glm::ivec2 size_{0};
  int previous_draw_fbo_ = 0;
};

}  // namespace qv
