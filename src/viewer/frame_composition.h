// frame_composition.h: how a frame's picture is put together from the scene layer (render/scene_layer.h)
// and what the framebuffer still holds. The scene is drawn into the layer only when its key changed
// (scene_key.h); the framebuffer is repainted everywhere, or, when it kept the last frame (the window's
// back buffer age is 1), only in the viewport if the scene changed and where the panels changed (their
// damage). It also remembers the quality of the picture on screen, which decides the next still frame.
// Pixel rectangles: framebuffer pixels, GL's origin (bottom-left).
#pragma once

#include <cstdint>
#include <vector>

#include "render/draw_region.h"
#include "render/scene_layer.h"
#include "viewer/frame_quality.h"
#include "viewer/scene_params.h"

namespace qv {

class FrameComposition {
 public:
  // Off (a headless picture): a frame without multisampling at full resolution draws straight into the
  // framebuffer instead of through the layer. On by default.
  void set_layers(bool on) { layers_ = on; }
  // For the next frame only: the bound framebuffer still holds the last frame, and the panels changed
  // `damage` since.
  void set_framebuffer_kept(bool kept, const std::vector<PixelRect>& damage);

  // --- A frame, in this order ---
  void begin_frame();
  // Whether this frame draws straight into the framebuffer (no layer: nothing to show again).
  bool draws_direct(const SceneDrawParams& params) const;
  // Whether the layer already holds the scene of `key`.
  bool layer_holds(std::uint64_t key) const { return layer_.valid() && key == layer_key_; }
  SceneLayer& layer() { return layer_; }
  // The scene was drawn: into the layer (with its key), or straight over the whole framebuffer.
  void drew_into_layer(std::uint64_t key);
  void drew_direct(glm::ivec2 framebuffer_size);
  // Repaints the framebuffer from the layer: everything, or only what changed (see above).
  void present(const SceneDrawParams& params);
  // The quality of the picture now on screen (a layer shown again has the picture this quality draws).
  void shown(const FrameQuality& quality, int still_samples);

  // --- What the last frame did ---
  // Where it repainted the framebuffer (disjoint): the panels are laid over exactly these.
  const std::vector<PixelRect>& repainted() const { return repainted_; }
  // Repaints the whole framebuffer from the layer (a screenshot without panels).
  void repaint_all(glm::ivec2 framebuffer_size);
  bool scene_drawn() const { return scene_drawn_; }
  long long scene_draws() const { return scene_draws_; }
  // The picture on screen is an interactive frame; the still frame's first picture, not antialiased; less
  // than the full picture (a level, fewer samples, a smaller scale).
  bool shown_interactive() const { return shown_interactive_; }
  bool shown_draft() const { return shown_draft_; }
  bool shown_reduced() const { return shown_reduced_; }

 private:
  SceneLayer layer_;
  std::uint64_t layer_key_ = 0;
  bool layers_ = true;
  bool framebuffer_kept_ = false;
  std::vector<PixelRect> damage_, repainted_;
  glm::ivec2 repainted_size_{0};
  PixelRect repainted_view_;
  bool scene_drawn_ = false;
  long long scene_draws_ = 0;
  bool shown_interactive_ = false;
  bool shown_draft_ = false;
  bool shown_reduced_ = false;
};

}  // namespace qv
