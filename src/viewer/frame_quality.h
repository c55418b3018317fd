// frame_quality.h: how a frame draws the 3D view. The still frame is the full picture; an interactive
// frame (a drag, a spin, an animation) drops what costs most on a software renderer, in this order: the
// full mesh for a simplified level (mesh/mesh_lod.h), multisampling, then resolution (drawn smaller and
// stretched). InteractiveQuality picks the step from measured frame times, so a fast machine or a small
// model keeps the full picture while it moves.
#pragma once

#include <cstddef>
#include <vector>

namespace qv {

struct FrameQuality {
  int lod_level = 0;   // 0: the full mesh; n: the n-th simplified level (past the last: the coarsest)
  int samples = 0;     // multisampling of the scene (0 or 1: none)
  float scale = 1.0f;  // the scene's resolution relative to the framebuffer, in (0, 1]
  bool interactive = false;
  bool operator==(const FrameQuality& o) const {
    return lod_level == o.lod_level && samples == o.samples && scale == o.scale && interactive == o.interactive;
  }
  bool operator!=(const FrameQuality& o) const { return !(*this == o); }
};

class InteractiveQuality {
 public:
  // 60 frames a second: a frame over kSlowMs steps down at once; kFastFrames frames in a row under
  // kFastMs step back up (one step costs at most about twice the next: halving the margin keeps it from
  // oscillating).
  static constexpr double kSlowMs = 15.0;
  static constexpr double kFastMs = 6.5;
  static constexpr int kFastFrames = 8;
  static constexpr float kMinScale = 0.35f;
  // A mesh of fewer triangles never drops resolution: drawing it costs little, so a slow frame is the
  // window's other work, which a smaller scene does not save, and the model would only turn blocky.
  static constexpr std::size_t kReduceResolutionFromTriangles = 50000;

  // The steps for a model of `triangles` triangles with `lod_levels` simplified levels, a still frame of
  // `still_samples`; back to the full picture until frames are measured.
  void reset(int lod_levels, int still_samples, std::size_t triangles = kReduceResolutionFromTriangles);
  FrameQuality still() const;
  // The still frame's first picture when it follows interactive frames without multisampling: the full
  // mesh at full resolution, not yet antialiased (the still frame itself follows).
  FrameQuality draft_still() const { return {0, 0, 1.0f, false}; }
  FrameQuality interactive() const;
  // The coarsest step: what a headless interactive picture draws (no timing there).
  FrameQuality coarsest() const;
  // A still frame's time: before any interactive frame was measured, a slow still frame starts the
  // first drag at a step it predicts, instead of at the full picture.
  void report_still(double frame_ms);
  // An interactive frame's time, from its first event to the end of its swap.
  void report_interactive(double frame_ms);
  int step() const { return step_; }
  int step_count() const { return static_cast<int>(steps_.size()); }

 private:
  std::vector<FrameQuality> steps_{FrameQuality{}};
  int still_samples_ = 0;
  int step_ = 0;
  int fast_run_ = 0;
  bool measured_ = false;
};

}  // namespace qv
