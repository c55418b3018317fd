#include "lessons/interpolation_player.h"

#include <algorithm>
#include <cmath>

#include "math/interpolation.h"

namespace qv {

const char* name_of(InterpolationMethod method) {
  switch (method) {
    case InterpolationMethod::euler_lerp: return "Euler lerp";
    case InterpolationMethod::matrix_lerp: return "matrix lerp";
    case InterpolationMethod::nlerp: return "nlerp";
    case InterpolationMethod::slerp: return "slerp";
    case InterpolationMethod::spline: return "spline through keys";
    case InterpolationMethod::bezier: return "Bezier, 4 controls";
  }
  return "?";
}

std::pair<glm::dquat, glm::dquat> bezier_controls(const InterpolationSetup& setup) {
  if (setup.controls_set) return {setup.control1, setup.control2};
  return {slerp(setup.from, setup.to, 1.0 / 3.0), slerp(setup.from, setup.to, 2.0 / 3.0)};
}

Expected<SlerpPlan> slerp_plan(const InterpolationSetup& setup) {
  if (!setup.long_way) return plan_slerp(setup.from, setup.to, SlerpArc::shortest);
  // The literal arc to the sign of `to` in the far hemisphere is the long way.
  const glm::dquat far = glm::dot(setup.from, setup.to) >= 0.0 ? -setup.to : setup.to;
  return plan_slerp(setup.from, far, SlerpArc::literal);
}

std::optional<glm::dquat> interpolate(InterpolationMethod method, const InterpolationSetup& setup, double t) {
  if (!std::isfinite(t)) return std::nullopt;
  switch (method) {
    case InterpolationMethod::euler_lerp: return euler_lerp(setup.from, setup.to, setup.convention, t);
    case InterpolationMethod::matrix_lerp: return matrix_lerp_projected(setup.from, setup.to, t);
    case InterpolationMethod::nlerp: return nlerp(setup.from, setup.to, t);
    case InterpolationMethod::slerp: {
      if (!setup.long_way) return slerp(setup.from, setup.to, t);
      const Expected<SlerpPlan> plan = slerp_plan(setup);
      if (!plan) return std::nullopt;
      return slerp_along(*plan, t);
    }
    case InterpolationMethod::bezier: {
      auto [c1, c2] = bezier_controls(setup);
      return bezier(setup.from, c1, c2, setup.to, t);
    }
    case InterpolationMethod::spline: {
      std::vector<glm::dquat> keys;
      keys.reserve(setup.middle_keys.size() + 2);
      keys.push_back(setup.from);
      keys.insert(keys.end(), setup.middle_keys.begin(), setup.middle_keys.end());
      keys.push_back(setup.to);
      OrientationSpline spline(std::move(keys));
      return spline.evaluate(t * (spline.key_count() - 1));
    }
  }
  return std::nullopt;
}

std::vector<double> angular_speed_curve(InterpolationMethod method, const InterpolationSetup& setup, int samples,
                                        std::vector<int>* gaps) {
  samples = std::max(samples, 2);
  std::vector<double> speeds(static_cast<std::size_t>(samples), 0.0);
  if (gaps) gaps->clear();
  // One spline for the whole curve: building it per sample would redo the tangents 3 times per point.
  std::optional<OrientationSpline> spline;
  if (method == InterpolationMethod::spline) {
    std::vector<glm::dquat> keys{setup.from};
    keys.insert(keys.end(), setup.middle_keys.begin(), setup.middle_keys.end());
    keys.push_back(setup.to);
    spline.emplace(std::move(keys));
  }
  bool missing = false;
  auto curve = [&](double t) {
    if (spline) return spline->evaluate(std::clamp(t, 0.0, 1.0) * (spline->key_count() - 1));
    std::optional<glm::dquat> q = interpolate(method, setup, std::clamp(t, 0.0, 1.0));
    if (!q) {
      missing = true;
      return setup.from;
    }
    return *q;
  };
  for (int i = 0; i < samples; ++i) {
    double t = static_cast<double>(i) / (samples - 1);
    missing = false;
    double w = angular_speed(curve, t, 1e-5);
    if (missing || !std::isfinite(w)) {
      if (gaps) gaps->push_back(i);
      continue;
    }
    speeds[static_cast<std::size_t>(i)] = w * (180.0 / 3.14159265358979323846);  // rad -> degrees
  }
  return speeds;
}

bool advance(InterpolationPlayer& p, double dt_s) {
  if (!p.playing || !(dt_s > 0.0) || !std::isfinite(dt_s) || !(p.duration_s > 0.0)) return false;
  double before = p.t;
  double next = p.t + dt_s / p.duration_s;  // loop and once run forwards
  switch (p.mode) {
    case PlayMode::loop: next = next - std::floor(next); break;
    case PlayMode::ping_pong: {
      // Unfold the back-and-forth onto a circle of length 2 (s = t going up, 2 - t coming down), step
      // there, and fold back: a long step covers as many reflections as it needs.
      double s = p.direction > 0 ? p.t : 2.0 - p.t;
      s = std::fmod(s + dt_s / p.duration_s, 2.0);
      p.direction = s <= 1.0 ? 1 : -1;
      next = s <= 1.0 ? s : 2.0 - s;
      break;
    }
    case PlayMode::once:
      if (next >= 1.0) {
        next = 1.0;
        p.playing = false;
      }
      break;
  }
  p.t = std::clamp(next, 0.0, 1.0);
  return p.t != before;
}

void scrub(InterpolationPlayer& p, double t) {
  p.playing = false;
  if (std::isnan(t)) return;
  p.t = std::clamp(t, 0.0, 1.0);
}

void play(InterpolationPlayer& p) {
  if (p.mode == PlayMode::once && p.t >= 1.0) p.t = 0.0;
  if (p.mode != PlayMode::ping_pong) p.direction = 1;
  p.playing = true;
}

void pause(InterpolationPlayer& p) { p.playing = false; }

}  // namespace qv
