#include "trackball/closed_loop.h"

#include <algorithm>
#include <cmath>

#include "trackball/trackball.h"

namespace qv {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

double closed_loop_net_rotation_deg(const TrackballSettings& settings, DragMode mode, const ClosedLoop& loop) {
  TrackballSettings s = settings;
  s.mode = mode;
  s.spin = false;  // the loop's rotation, not a flick's after it
  if (!validate(s)) return 0.0;
  Trackball tb(s);
  const glm::vec2 window(800.0f, 800.0f);
  tb.set_viewport(window);
  const BallGeometry& ball = tb.ball();
  const double rho = std::clamp(loop.circle_radius, 0.0, 0.999);
  const int steps = std::clamp(loop.steps, 8, 100000);
  auto at = [&](int k) {
    const double phi = 2.0 * kPi * k / steps;
    return ball_to_window(glm::vec2(float(rho * std::cos(phi)), float(rho * std::sin(phi))), ball);
  };
  tb.press(at(0), {}, 0.0);
  for (int k = 1; k <= steps; ++k) tb.move(at(k), 1e-3 * k);
  tb.release(at(steps), 1e-3 * steps);
  const glm::quat q = tb.orientation();
  return 2.0 * std::acos(std::min(1.0, double(std::fabs(q.w)))) * 180.0 / kPi;
}

double incremental_circle_closed_form_deg(double circle_radius) {
  const double rho = std::clamp(circle_radius, 0.0, 1.0);
  return 2.0 * kPi * (1.0 - std::sqrt(1.0 - rho * rho)) * 180.0 / kPi;
}

}  // namespace qv
