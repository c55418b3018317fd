// double_click.h: when a left press is the second click of a double-click (the rotation centre is then
// picked, which draws a whole frame): within 0.3 s and 4 window units of the press before it; a third
// press starts a new pair. The viewer decides by this, and a replay's work is counted by it before the
// replay runs. Times in seconds, positions in window units.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace qv {

class DoubleClick {
 public:
  static constexpr double kMaxIntervalS = 0.3;
  static constexpr float kMaxDistance = 4.0f;  // the second press must land this close to the first

  // A left press at t_s, px: true when it completes a double-click.
  bool press(double t_s, glm::vec2 px) {
    const bool second = last_s_ >= 0.0 && t_s - last_s_ < kMaxIntervalS && glm::length(px - last_px_) < kMaxDistance;
    last_s_ = second ? -1.0 : t_s;
    last_px_ = px;
    return second;
  }

 private:
  double last_s_ = -1.0;  // the pair's first press; -1 when none is open
  glm::vec2 last_px_{0.0f};
};

}  // namespace qv
