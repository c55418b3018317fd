#include "hosts/frame_stats.h"

#include <algorithm>
#include <cmath>

namespace qv {

void TimeHistogram::add(double ms) {
  if (!std::isfinite(ms) || ms < 0.0) ms = 0.0;
  const auto bin = static_cast<std::size_t>(std::min(ms / kBinMs, static_cast<double>(kBins - 1)));
  ++bins_[bin];
  ++count_;
  max_ = std::max(max_, ms);
}

double TimeHistogram::percentile(double p) const {
  if (count_ == 0) return 0.0;
  // Nearest rank: the smallest sample with at least p % of the samples at or below it.
  const auto rank = static_cast<unsigned long long>(std::ceil(p / 100.0 * static_cast<double>(count_)));
  unsigned long long seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (seen >= std::max(rank, 1ull)) return std::min((static_cast<double>(i) + 0.5) * kBinMs, max_);
  }
  return max_;
}

}  // namespace qv
