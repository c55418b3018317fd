#include "viewer/frame_composition.h"

#include "render/pixel_rects.h"

namespace qv {

void FrameComposition::set_framebuffer_kept(bool kept, const std::vector<PixelRect>& damage) {
  framebuffer_kept_ = kept;
  damage_.assign(damage.begin(), damage.end());
}

void FrameComposition::begin_frame() {
  scene_drawn_ = false;
  repainted_.clear();
}

bool FrameComposition::draws_direct(const SceneDrawParams& params) const {
  return !layers_ && params.samples <= 1 && params.scale == 1.0f;
}

void FrameComposition::drew_into_layer(std::uint64_t key) {
  layer_key_ = key;
  scene_drawn_ = true;
  ++scene_draws_;
}

void FrameComposition::drew_direct(glm::ivec2 framebuffer_size) {
  // One frame has nothing to show again, and llvmpipe compiles the layer's copy shader anew in every
  // process (~30 ms): the layer is not kept.
  layer_.invalidate();
  scene_drawn_ = true;
  ++scene_draws_;
  repainted_.assign(1, PixelRect{0, 0, framebuffer_size.x, framebuffer_size.y});
  repainted_size_ = {0, 0};  // the next frame through the layer repaints everything
  framebuffer_kept_ = false;
  damage_.clear();
}

void FrameComposition::present(const SceneDrawParams& params) {
  const glm::ivec2 size = params.framebuffer_size;
  const PixelRect& view_out = params.view_on_screen;
  repainted_.clear();
  if (!framebuffer_kept_ || size != repainted_size_ || view_out != repainted_view_) {
    repainted_.push_back({0, 0, size.x, size.y});
  } else {
    if (scene_drawn_) repainted_.push_back(view_out);
    repainted_.insert(repainted_.end(), damage_.begin(), damage_.end());
    merge_rects(repainted_);
  }
  for (const PixelRect& r : repainted_) layer_.present(size, r);
  repainted_size_ = size;
  repainted_view_ = view_out;
  framebuffer_kept_ = false;
  damage_.clear();
}

void FrameComposition::shown(const FrameQuality& quality, int still_samples) {
  shown_interactive_ = quality.interactive;
  shown_draft_ = !quality.interactive && quality.samples < still_samples;
  shown_reduced_ = quality.lod_level != 0 || quality.samples < still_samples || quality.scale < 1.0f;
}

void FrameComposition::repaint_all(glm::ivec2 framebuffer_size) {
  repainted_.assign(1, PixelRect{0, 0, framebuffer_size.x, framebuffer_size.y});
  layer_.present(framebuffer_size, repainted_.front());
}

}  // namespace qv
