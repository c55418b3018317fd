#include "viewer/frame_quality.h"

#include <algorithm>

namespace qv {

void InteractiveQuality::reset(int lod_levels, int still_samples, std::size_t triangles) {
  still_samples_ = still_samples > 1 ? still_samples : 0;
  steps_.clear();
  for (int level = 0; level <= std::max(lod_levels, 0); ++level) steps_.push_back({level, still_samples_, 1.0f, true});
  const int coarsest = std::max(lod_levels, 0);
  if (still_samples_ > 1) steps_.push_back({coarsest, 0, 1.0f, true});
  if (triangles >= kReduceResolutionFromTriangles) {
    steps_.push_back({coarsest, 0, 0.75f, true});
    steps_.push_back({coarsest, 0, 0.5f, true});
    steps_.push_back({coarsest, 0, kMinScale, true});
  }
  step_ = 0;
  fast_run_ = 0;
  measured_ = false;
}

FrameQuality InteractiveQuality::still() const { return {0, still_samples_, 1.0f, false}; }

FrameQuality InteractiveQuality::interactive() const { return steps_[std::size_t(step_)]; }

FrameQuality InteractiveQuality::coarsest() const { return steps_.back(); }

void InteractiveQuality::report_still(double frame_ms) {
  if (measured_) return;
  // Each step roughly halves the cost of the one before it (a level has a quarter of the triangles, no
  // multisampling a quarter of the samples, 0.75 and 0.5 scale about half the pixels each).
  int step = 0;
  for (double ms = frame_ms; ms > kSlowMs && step + 1 < step_count(); ms *= 0.5) ++step;
  step_ = step;
}

void InteractiveQuality::report_interactive(double frame_ms) {
  measured_ = true;
  if (frame_ms > kSlowMs) {
    fast_run_ = 0;
    step_ = std::min(step_ + (frame_ms > 2.0 * kSlowMs ? 2 : 1), step_count() - 1);
  } else if (frame_ms < kFastMs && step_ > 0) {
    if (++fast_run_ >= kFastFrames) {
      --step_;
      fast_run_ = 0;
    }
  } else {
    fast_run_ = 0;
  }
}

}  // namespace qv
