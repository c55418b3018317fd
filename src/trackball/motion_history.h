// motion_history.h: the last orientations of a drag with their times, to measure the angular velocity at
// release over wall-clock time (not over a number of events). A fixed ring: recording never allocates.
// Times in seconds, angles in radians; the velocity's axis is in the coordinates of the given frame, the
// rotation applied last (world: q1 = d * q0) or first (object: q1 = q0 * d).
#pragma once

#include <array>
#include <cstddef>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "trackball/trackball_settings.h"

namespace qv {

struct AngularVelocity {
  glm::vec3 axis{0.0f, 0.0f, 1.0f};  // unit
  double speed_rad_s = 0.0;          // >= 0
};

class MotionHistory {
 public:
  static constexpr std::size_t kCapacity = 64;

  void clear() { count_ = 0; }
  void add(double t_s, const glm::quat& orientation);
  std::size_t size() const { return count_; }
  // The newest sample's time; minus infinity when there is none.
  double newest_time_s() const;

  // The mean angular velocity from the oldest sample no older than window_s before t_end_s to the newest
  // sample, divided by the time from that sample to t_end_s (a pause before release slows the result).
  // When only the newest sample is that recent, the one before it is the start; when the start is less
  // than kMinSpanS before t_end_s (events a slow frame delivered together carry one time), older samples
  // are, until the span reaches it. Nothing (speed 0) when the newest sample is older than window_s, or
  // there are fewer than two samples.
  static constexpr double kMinSpanS = 0.008;
  AngularVelocity velocity(double t_end_s, double window_s, RotationFrame frame) const;

 private:
  struct Sample {
    double t_s;
    glm::quat q;
  };
  const Sample& from_newest(std::size_t i) const { return ring_[(head_ + kCapacity - 1 - i) % kCapacity]; }

  std::array<Sample, kCapacity> ring_{};
  std::size_t head_ = 0;  // next slot to write
  std::size_t count_ = 0;
};

}  // namespace qv
