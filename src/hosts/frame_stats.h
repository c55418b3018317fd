// frame_stats.h: the window's frame times for STATE.json's "frames" (scripts/state_json.h). Times go into
// a fixed histogram (0.05 ms bins up to 5 s, the maximum kept exactly), so a session of any length takes
// the same memory; percentiles are read to the bin's middle.
#pragma once

#include <array>
#include <cstdint>

#include "scripts/state_json.h"

namespace qv {

class TimeHistogram {
 public:
  static constexpr double kBinMs = 0.05;
  static constexpr int kBins = 100000;  // 5 s; longer frames count in the last bin
  void add(double ms);
  unsigned long long count() const { return count_; }
  // The nearest-rank percentile (0 < p <= 100); 0 without samples.
  double percentile(double p) const;
  double max() const { return max_; }
  FrameReport::Times report() const { return {count_, percentile(50), percentile(95), max_}; }

 private:
  std::array<std::uint32_t, kBins> bins_{};
  unsigned long long count_ = 0;
  double max_ = 0.0;
};

struct FrameStats {
  unsigned long long drawn = 0;
  TimeHistogram interactive, still, still_after_input;
  // input_wait is the window session's (hosts/input_wait.h): left empty here.
  FrameReport report() const { return {drawn, interactive.report(), still.report(), still_after_input.report(), {}}; }
};

}  // namespace qv
