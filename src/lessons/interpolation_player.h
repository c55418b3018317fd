// interpolation_player.h: the Interpolation panel's model, without ImGui: two orientations (optional
// middle keys for the spline through keys, two middle controls for the cubic Bezier), the six methods of the lecture's
// (G. Zachmann, "Rotationen", Computer-Graphik I, University of Bremen) comparison, and a player that maps wall-clock
// time to t in [0, 1] (play, pause, scrub, loop or ping-pong). Times in seconds.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "error/error.h"
#include "math/euler.h"
#include "math/interpolation.h"

namespace qv {

enum class InterpolationMethod { euler_lerp, matrix_lerp, nlerp, slerp, spline, bezier };
inline constexpr int kInterpolationMethodCount = 6;
// "Euler lerp", "matrix lerp", "nlerp", "slerp", "spline through keys", "Bezier, 4 controls"
const char* name_of(InterpolationMethod method);

struct InterpolationSetup {
  glm::dquat from{1.0, 0.0, 0.0, 0.0};  // unit
  glm::dquat to{1.0, 0.0, 0.0, 0.0};    // unit
  std::vector<glm::dquat> middle_keys;  // spline only: it passes through from, these, to
  // Bezier only: the middle controls q1, q2 of bezier(from, q1, q2, to). Until they are set they sit on
  // the slerp arc at 1/3 and 2/3, where the curve is the slerp itself.
  bool controls_set = false;
  glm::dquat control1{1.0, 0.0, 0.0, 0.0}, control2{1.0, 0.0, 0.0, 0.0};  // unit
  EulerConvention convention;                                             // Euler lerp only
  // slerp only: take the other arc of the great circle through from and to on S3 (the literal arc to
  // whichever of +-to lies in the far hemisphere): the same end rotation, turned 360 degrees minus the
  // short turn, about the opposite axis direction. The double cover made visible.
  bool long_way = false;
};

// The arc slerp takes for the setup (math/interpolation.h's plan_slerp); an error when there is none
// (the long way between equal rotations: a whole turn about no axis in particular).
Expected<SlerpPlan> slerp_plan(const InterpolationSetup& setup);

// The orientation at t (unit). Euler lerp interpolates the angles of `convention`; matrix lerp is the
// entry-wise lerp projected back onto the rotations, which does not exist where the lerped matrix is
// singular (180 degrees apart at t = 1/2): then nothing. Bezier: math/interpolation.h's bezier(), De
// Casteljau's construction by slerp on four controls (from, the two controls, to). Spline: the same
// construction on the C1 spline (math/interpolation.h's OrientationSpline) through from, middle_keys, to, t spread
// evenly over the segments. The Bezier's middle controls: setup.control1 and control2 once set, else slerp(from, to,
// 1/3 and 2/3).
std::pair<glm::dquat, glm::dquat> bezier_controls(const InterpolationSetup& setup);

std::optional<glm::dquat> interpolate(InterpolationMethod method, const InterpolationSetup& setup, double t);

// Angular speed in degrees per unit t (the unit `quatview rotation interpolate` prints) at `samples` evenly spaced t in
// [0, 1] (samples >= 2). Points where the method has no orientation are 0 and listed in *gaps when given.
std::vector<double> angular_speed_curve(InterpolationMethod method, const InterpolationSetup& setup, int samples,
                                        std::vector<int>* gaps = nullptr);

enum class PlayMode { loop, ping_pong, once };

struct InterpolationPlayer {
  double t = 0.0;  // in [0, 1]
  bool playing = false;
  double duration_s = 2.0;  // from t = 0 to t = 1; > 0
  PlayMode mode = PlayMode::ping_pong;
  int direction = 1;  // +1 or -1 (ping-pong)
};

// Moves t on by dt_s / duration_s; returns whether t changed. Paused, a non-positive or non-finite dt,
// or a non-positive duration is a no-op. `once` stops at 1 and pauses.
bool advance(InterpolationPlayer& player, double dt_s);
// Sets t (clamped to [0, 1]; NaN is ignored) and pauses: dragging the scrub bar takes over from play.
void scrub(InterpolationPlayer& player, double t);
// Starts playing; from the end in `once` mode it restarts at 0.
void play(InterpolationPlayer& player);
void pause(InterpolationPlayer& player);

}  // namespace qv
