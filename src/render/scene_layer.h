// scene_layer.h: the 3D view drawn once into an offscreen colour buffer and copied to the screen as often
// as needed. A frame whose scene did not change (a hover over a panel, the trailing frame Mesa's X
// swap needs) copies the layer again instead of drawing the model again. The still frame is drawn at full
// size, multisampled when asked, and resolved into the layer; an interactive frame is drawn smaller and
// stretched with linear filtering when copied.
#pragma once

#include <glm/vec2.hpp>

#include "render/draw_region.h"
#include "render/gl_object.h"

namespace qv {

class SceneLayer {
 public:
  // Binds a framebuffer of `size` pixels (colour and depth) to draw the scene into, multisampled when
  // samples > 1 (the driver may round samples up). The caller then clears and draws as into any framebuffer.
  void begin(glm::ivec2 size, int samples);
  // Resolves the multisampled drawing into the layer and binds the framebuffer that was bound before begin.
  void end();
  // A drawing in pieces (a still frame between event polls): suspend() binds the framebuffer bound before
  // begin, leaving the drawing unresolved and the layer invalid; resume() binds the drawing again as it was.
  void suspend();
  void resume();
  // Copies the part of the layer that lands on `region` of the bound framebuffer of output_size pixels
  // (the layer spans the whole framebuffer; scissor off), stretched with linear filtering when the layer
  // is smaller. Does nothing before the first begin/end.
  void present(glm::ivec2 output_size, const PixelRect& region) const;
  bool valid() const { return valid_; }
  glm::ivec2 size() const { return size_; }
  long long allocations() const { return allocations_; }  // how often its buffers were (re)allocated
  int samples() const { return samples_; }
  // Drops the contents (a new context state, a resize): the next frame must draw the scene.
  void invalidate() { valid_ = false; }
  // Allocates the buffers for `size` and `samples` and writes them once (cleared, resolved), holding no
  // picture: llvmpipe takes fresh memory's page faults at the first write, 46–104 ms a layer at 1280×720
  // on a 2-core AMD EPYC, so a host pays them while idle instead of in the first frame of a drag.
  void prepare(glm::ivec2 size, int samples);

 private:
  void allocate(glm::ivec2 size, int samples);

  GlFramebuffer layer_fbo_;
  GlRenderbuffer layer_color_, layer_depth_;
  GlFramebuffer msaa_fbo_;
  GlRenderbuffer msaa_color_, msaa_depth_;
  glm::ivec2 size_{0};
  int samples_ = 0;
  int previous_draw_fbo_ = 0;
  int previous_read_fbo_ = 0;
  bool valid_ = false;
  long long allocations_ = 0;
};

}  // namespace qv
