// ball_geometry.h: the trackball's circle (or ellipse) on the window, and the map from a pointer position
// to ball coordinates. Window units: origin top-left, y down (HiDPI framebuffer units never appear here).
// Ball coordinates: origin at the ball centre, y up, one unit = the ball radius.
#pragma once

#include <glm/vec2.hpp>

#include "trackball/trackball_settings.h"

namespace qv {

struct BallGeometry {
  glm::vec2 center_px{0.0f};
  glm::vec2 radius_px{1.0f};  // x and y radii; equal for BallShape::circle
};

// The default ball for a window: centred (unless center_px is given), radius radius_fraction of half the
// shorter side (circle) or of each half side (ellipse). A zero or negative size gives a 1 px ball so that
// nothing divides by zero; the Trackball ignores input until it has a real size.
BallGeometry ball_geometry(glm::vec2 window_size, BallShape shape, float radius_fraction,
                           const glm::vec2* center_px = nullptr);

// Pointer (window units) to ball coordinates.
inline glm::vec2 window_to_ball(glm::vec2 px, const BallGeometry& ball) {
  return {(px.x - ball.center_px.x) / ball.radius_px.x, (ball.center_px.y - px.y) / ball.radius_px.y};
}

// Ball coordinates to window units (for overlays).
inline glm::vec2 ball_to_window(glm::vec2 p, const BallGeometry& ball) {
  return {ball.center_px.x + p.x * ball.radius_px.x, ball.center_px.y - p.y * ball.radius_px.y};
}

}  // namespace qv
