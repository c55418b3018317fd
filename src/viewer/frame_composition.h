// frame_composition.h: how a frame's picture is put together from the scene layer (render/scene_layer.h)
// and what the framebuffer still holds. The scene is drawn into the layer only when its key changed
// (scene_key.h); the framebuffer is repainted everywhere, or, when it kept the last frame (the window's
// back buffer age is 1), only in the viewport if the scene changed and where the panels changed (their
// damage). It also remembers the quality of the picture on screen, which decides the next still frame.
// The window's still frame may be drawn in pieces between event polls (a range of the mesh's indices
// each, sized to take kPieceTargetMs) into a layer other than the one shown, shown only when complete
// and abandoned when input changes the scene: no input waits behind it. Pixel rectangles: framebuffer
// pixels, GL's origin (bottom-left).
#pragma once

#include <cstddef>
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
  bool layer_holds(std::uint64_t key) const { return scene_layers_[front_].valid() && key == layer_key_; }
  // The layer a whole scene of `size` and `samples` is drawn into (drew_into_layer then shows it): one
  // already allocated so, never the still frame's in progress. Interactive frames, the draft and two
  // multisampled still frames (the one shown and the next) each keep a layer of their own: reallocating
  // a multisampled buffer costs as much as drawing into it (fresh memory's page faults; measured 290 ms
  // at 1280x720 on a loaded 2-core AMD EPYC, where a piece takes 6 ms).
  SceneLayer& layer_to_draw(glm::ivec2 size, int samples);
  // The scene was drawn: into the layer (with its key), or straight over the whole framebuffer.
  void drew_into_layer(std::uint64_t key);
  void drew_direct(glm::ivec2 framebuffer_size);
  // Repaints the framebuffer from the layer: everything, or only what changed (see above).
  void present(const SceneDrawParams& params);
  // The quality of the picture now on screen (a layer shown again has the picture this quality draws).
  void shown(const FrameQuality& quality, int still_samples);

  // --- A still frame in pieces ---
  // A piece's drawing time aimed at: under a 60 Hz frame with the event poll and the swap beside it.
  static constexpr double kPieceTargetMs = 6.0;
  // Starts drawing the scene of `key` (`indices` in all) into the second layer; the shown one stays.
  void start_still(std::uint64_t key, std::size_t indices, const FrameQuality& quality, glm::ivec2 layer_size);
  bool still_pending() const { return pending_; }
  std::uint64_t still_key() const { return still_key_; }
  const FrameQuality& still_quality() const { return still_quality_; }
  SceneLayer& still_layer() { return scene_layers_[still_target_]; }
  // Its steps, each a piece of its own: the layer cleared, ranges of the indices drawn, the layer resolved
  // (multisampling's fixed costs are as long as a piece of the mesh, or longer).
  enum class StillStep { clear, draw, resolve };
  StillStep next_step() const;
  // The next range to draw: [first, first + count) of the indices, sized from the pieces measured so far.
  IndexRange next_piece() const;
  // A step done in `ms` (its GL work finished); for a draw step, the range it drew.
  void step_done(StillStep step, double ms, const IndexRange& drawn = {0, 0});
  bool still_complete() const { return pending_ && resolved_; }
  // The completed still frame becomes the shown layer: this frame's present() shows it when it finished
  // during a frame, else the next frame's.
  void finish_still(bool during_frame);
  void abandon_still();
  // Tests: every piece this many indices and one piece per call of Viewer::draw_still_pieces, whatever
  // the time (0: sized by time).
  void set_piece_indices(std::size_t indices) { fixed_piece_ = indices; }
  bool fixed_pieces() const { return fixed_piece_ > 0; }
  long long pieces_drawn() const { return pieces_drawn_; }
  long long stills_abandoned() const { return stills_abandoned_; }
  // The drawing time of the still frame this frame shows when it was finished in pieces between frames
  // (their sum; 0 otherwise), for the frame-time report.
  double shown_pieces_ms() const { return shown_pieces_ms_; }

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

  // --- Layers made ready while idle ---
  struct LayerShape {
    glm::ivec2 size{0};
    int samples = 0;  // 0 or > 1
  };
  // Prepares (SceneLayer::prepare) one shape of `wanted` that no layer has yet, in a layer that has none
  // of them and is neither shown nor the still frame's in progress: a drag then finds every layer it
  // draws into allocated. False when every wanted shape is there, or no layer is free for it.
  bool prepare_layer(const std::vector<LayerShape>& wanted);
  long long layer_allocations() const;  // over every layer, since the start

 private:
  // A layer of `size` and `samples` (0 or > 1) that is neither `avoid` nor the still frame's in progress.
  int pick_layer(glm::ivec2 size, int samples, int avoid) const;

  static constexpr int kLayers = 4;
  SceneLayer scene_layers_[kLayers];
  int front_ = 0;         // the layer shown
  int target_ = 0;        // the layer the current whole draw goes into
  int still_target_ = 1;  // the layer the still frame in pieces goes into
  std::uint64_t layer_key_ = 0;
  bool pending_ = false;
  bool finished_still_ = false;  // finished since the last frame: the next one shows it
  std::uint64_t still_key_ = 0;
  FrameQuality still_quality_;
  std::size_t still_indices_ = 0, still_next_ = 0;
  bool begun_ = false, resolved_ = false;
  double still_ms_ = 0.0, shown_pieces_ms_ = 0.0, finished_ms_ = 0.0;
  // Measured drawing speed, per multisampled or not (about 3x apart on a software renderer).
  double ms_per_index_[2] = {0.0, 0.0};
  std::size_t fixed_piece_ = 0;
  long long pieces_drawn_ = 0, stills_abandoned_ = 0;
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
