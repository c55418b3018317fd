// trackball_drag_util.h: a Trackball on a window of a given size, and a drag through points at 10 ms per
// event (window units, origin top-left), for the Trackball's tests.
#pragma once

#include <vector>

#include <glm/vec2.hpp>

#include "trackball/trackball.h"

namespace qv::test {

inline Trackball make(glm::vec2 size, TrackballSettings s = {}) {
  Trackball tb(s);
  tb.set_viewport(size);
  return tb;
}

// Returns the time of the release.
inline double drag(Trackball& tb, const std::vector<glm::vec2>& points, double t0 = 0.0, PressOptions mods = {}) {
  double t = t0;
  tb.press(points.front(), mods, t);
  for (size_t i = 1; i < points.size(); ++i) tb.move(points[i], t += 0.01);
  tb.release(points.back(), t);
  return t;
}

}  // namespace qv::test
