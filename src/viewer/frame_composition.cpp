#include "viewer/frame_composition.h"

#include <algorithm>
#include <cmath>

#include "render/pixel_rects.h"

namespace qv {

void FrameComposition::set_framebuffer_kept(bool kept, const std::vector<PixelRect>& damage) {
  framebuffer_kept_ = kept;
  damage_.assign(damage.begin(), damage.end());
}

void FrameComposition::begin_frame() {
  // A still frame finished in pieces since the last frame is this frame's new scene.
  scene_drawn_ = finished_still_;
  shown_pieces_ms_ = finished_still_ ? finished_ms_ : 0.0;
  finished_still_ = false;
  repainted_.clear();
}

bool FrameComposition::draws_direct(const SceneDrawParams& params) const {
  return !layers_ && params.samples <= 1 && params.scale == 1.0f;
}

int FrameComposition::pick_layer(glm::ivec2 size, int samples, int avoid) const {
  samples = samples > 1 ? samples : 0;
  int unused = -1, other = -1, alike = -1;
  for (int i = 0; i < kLayers; ++i) {
    if (i == avoid || (pending_ && i == still_target_)) continue;
    const SceneLayer& l = scene_layers_[i];
    if (l.size() == size && l.samples() == samples) return i;
    if (l.size() == glm::ivec2(0) && unused < 0) unused = i;
    if (other < 0) other = i;
    // Else the smallest layer with these samples: an interactive frame at a new scale takes the old
    // scale's layer, not the draft's or a still frame's, which the next still frame would reallocate.
    const auto area = [](glm::ivec2 s) { return static_cast<long long>(s.x) * s.y; };
    if (l.samples() == samples && (alike < 0 || area(l.size()) < area(scene_layers_[alike].size()))) alike = i;
  }
  return unused >= 0 ? unused : alike >= 0 ? alike : other;
}

bool FrameComposition::prepare_layer(const std::vector<LayerShape>& wanted) {
  bool taken[kLayers] = {};
  const LayerShape* missing = nullptr;
  for (const LayerShape& w : wanted) {
    const int samples = w.samples > 1 ? w.samples : 0;
    int found = -1;
    for (int i = 0; i < kLayers && found < 0; ++i)
      if (!taken[i] && scene_layers_[i].size() == w.size && scene_layers_[i].samples() == samples) found = i;
    if (found >= 0) {
      taken[found] = true;
    } else if (!missing) {
      missing = &w;
    }
  }
  if (!missing) return false;
  for (int i = 0; i < kLayers; ++i) {
    if (taken[i] || (i == front_ && scene_layers_[i].valid()) || (pending_ && i == still_target_)) continue;
    scene_layers_[i].prepare(missing->size, missing->samples);
    return true;
  }
  return false;
}

long long FrameComposition::layer_allocations() const {
  long long n = 0;
  for (const SceneLayer& l : scene_layers_) n += l.allocations();
  return n;
}

SceneLayer& FrameComposition::layer_to_draw(glm::ivec2 size, int samples) {
  target_ = pick_layer(size, samples, -1);
  return scene_layers_[target_];
}

void FrameComposition::drew_into_layer(std::uint64_t key) {
  front_ = target_;
  layer_key_ = key;
  scene_drawn_ = true;
  ++scene_draws_;
}

void FrameComposition::drew_direct(glm::ivec2 framebuffer_size) {
  // One frame has nothing to show again, and llvmpipe compiles the layer's copy shader anew in every
  // process (~30 ms): the layer is not kept.
  scene_layers_[front_].invalidate();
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
  for (const PixelRect& r : repainted_) scene_layers_[front_].present(size, r);
  repainted_size_ = size;
  repainted_view_ = view_out;
  framebuffer_kept_ = false;
  damage_.clear();
}

void FrameComposition::start_still(std::uint64_t key, std::size_t indices, const FrameQuality& quality,
                                   glm::ivec2 layer_size) {
  still_target_ = pick_layer(layer_size, quality.samples, front_);
  pending_ = true;
  still_key_ = key;
  still_quality_ = quality;
  still_indices_ = indices;
  still_next_ = 0;
  still_ms_ = 0.0;
  begun_ = resolved_ = false;
}

FrameComposition::StillStep FrameComposition::next_step() const {
  if (!begun_) return StillStep::clear;
  return still_next_ < still_indices_ ? StillStep::draw : StillStep::resolve;
}

IndexRange FrameComposition::next_piece() const {
  // Before any piece is measured: a small first piece (30k indices: a few ms on llvmpipe at 1280x720).
  constexpr std::size_t kFirstPiece = 30000, kMinPiece = 3000;
  const double ms_per_index = ms_per_index_[still_quality_.samples > 1 ? 1 : 0];
  std::size_t count = fixed_piece_ > 0     ? fixed_piece_
                      : ms_per_index > 0.0 ? static_cast<std::size_t>(kPieceTargetMs / ms_per_index)
                                           : kFirstPiece;
  if (fixed_piece_ == 0) count = std::max(count, kMinPiece);
  return {still_next_, std::min(count, still_indices_ - still_next_)};
}

void FrameComposition::step_done(StillStep step, double ms, const IndexRange& piece) {
  still_ms_ += ms;
  ++pieces_drawn_;
  if (step == StillStep::clear) begun_ = true;
  if (step == StillStep::resolve) resolved_ = true;
  if (step != StillStep::draw) return;
  still_next_ = piece.first + piece.count;
  // A cautious estimate: a slower piece counts at once, a faster one only slowly (ranges of the mesh
  // differ in cost, back faces are culled cheaply, and a loaded machine stretches any of them).
  if (piece.count >= 3000 && ms > 0.0) {
    double& rate = ms_per_index_[still_quality_.samples > 1 ? 1 : 0];
    const double measured = ms / static_cast<double>(piece.count);
    rate = rate > 0.0 ? std::max(measured, 0.8 * rate) : measured;
  }
}

void FrameComposition::finish_still(bool during_frame) {
  front_ = still_target_;
  layer_key_ = still_key_;
  pending_ = false;
  finished_ms_ = still_ms_;
  if (during_frame)
    scene_drawn_ = true;
  else
    finished_still_ = true;
  ++scene_draws_;
}

void FrameComposition::abandon_still() {
  if (!pending_) return;
  pending_ = false;
  ++stills_abandoned_;
}

void FrameComposition::shown(const FrameQuality& quality, int still_samples) {
  shown_interactive_ = quality.interactive;
  shown_draft_ = !quality.interactive && quality.samples < still_samples;
  shown_reduced_ = quality.lod_level != 0 || quality.samples < still_samples || quality.scale < 1.0f;
}

void FrameComposition::repaint_all(glm::ivec2 framebuffer_size) {
  repainted_.assign(1, PixelRect{0, 0, framebuffer_size.x, framebuffer_size.y});
  scene_layers_[front_].present(framebuffer_size, repainted_.front());
}

}  // namespace qv
