#include "trackball/motion_history.h"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace qv {

void MotionHistory::add(double t_s, const glm::quat& orientation) {
  ring_[head_] = {t_s, orientation};
  head_ = (head_ + 1) % kCapacity;
  if (count_ < kCapacity) ++count_;
}

double MotionHistory::newest_time_s() const {
  return count_ == 0 ? -std::numeric_limits<double>::infinity() : from_newest(0).t_s;
}

AngularVelocity MotionHistory::velocity(double t_end_s, double window_s, RotationFrame frame) const {
  AngularVelocity result;
  if (count_ < 2) return result;
  const Sample& newest = from_newest(0);
  if (newest.t_s < t_end_s - window_s) return result;  // the pointer stopped before release
  std::size_t start = 1;
  while (start + 1 < count_ && from_newest(start + 1).t_s >= t_end_s - window_s) ++start;
  // Events that arrived together (a slow frame delivers its moves at one time) say nothing about the
  // time between them: measure from an older sample until the span is long enough to mean something.
  while (start + 1 < count_ && t_end_s - from_newest(start).t_s < kMinSpanS) ++start;
  const Sample& oldest = from_newest(start);
  const double span_s = t_end_s - oldest.t_s;
  if (!(span_s > 0.0)) return result;

  glm::quat d =
      frame == RotationFrame::world ? newest.q * glm::conjugate(oldest.q) : glm::conjugate(oldest.q) * newest.q;
  if (d.w < 0.0f) d = -d;  // the short way round
  const glm::vec3 v(d.x, d.y, d.z);
  const float s = glm::length(v);
  if (!(s > 1e-7f)) return result;
  result.axis = v / s;
  result.speed_rad_s = 2.0 * std::atan2(static_cast<double>(s), static_cast<double>(d.w)) / span_s;
  return result;
}

}  // namespace qv
