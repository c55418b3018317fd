// euler_demo.h: the animation of the lecture's (G. Zachmann, "Rotationen", Computer-Graphik I, University
// of Bremen) EulerAnglesViz demo without ImGui: orientations 1 and 2 as typed Euler triples (degrees, in
// the lecture's table order yaw, pitch, roll; a plain convention takes them as 1st, 2nd, 3rd), lerped as
// typed, angle by angle, and only then turned into a rotation through the preset's convention.
// Nothing is re-extracted, so 170 -> 190 turns 20 degrees and 0 -> 720 turns twice round, as the numbers
// say; the player maps time to t in [0, 1] at `speed_per_s` of the way per second.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "lessons/gimbal_presets.h"
#include "lessons/interpolation_player.h"
#include "math/euler.h"

namespace qv {

struct EulerDemo {
  glm::dvec3 from_deg{168.0, 2.7, 2.8};  // orientation 1: yaw, pitch, roll (the lecture's slide)
  glm::dvec3 to_deg{71.6, 55.1, 32.8};   // orientation 2: yaw, pitch, roll
  double speed_per_s = 0.25;             // of the way from 1 to 2, per second; in (0, 10]
  InterpolationPlayer player;            // t, play / pause, ping-pong
};

// The lecture's slider values (yaw 136, pitch 19.8, roll 12.8), in the table's order.
inline constexpr double kLectureSliderYawDeg = 136.0, kLectureSliderPitchDeg = 19.8, kLectureSliderRollDeg = 12.8;

// (1 - t) from + t to, per angle, in the table's order.
glm::dvec3 euler_demo_angles_deg(const EulerDemo& demo, double t);
// euler_degrees_to_quat of those angles put in the preset's letter order: the demo's orientation at t.
glm::dquat euler_demo_orientation(const EulerDemo& demo, const GimbalPreset& preset, double t);
// Moves the player on by dt_s at the demo's speed; returns whether t changed.
bool advance_euler_demo(EulerDemo& demo, double dt_s);

}  // namespace qv
