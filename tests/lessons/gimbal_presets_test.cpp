// Tests of ui/gimbal_presets.h: each named angle turns about the axis its name means (checked by which
// axis it leaves fixed), the aircraft preset is the lecture's R(r, p, y) product as the slide writes it
// (the slide's slider values turn 139.15 degrees, as `rotation convert rpy:12.8,19.8,136` does), the
// table is yaw, pitch, roll for every preset, and the Apollo 11 preset builds Rz(roll) Ry(yaw) Rx(pitch) from Collins'
// pad values, matrices written out by hand here.
#include "lessons/gimbal_presets.h"

#include "lessons/euler_demo.h"

#include <cmath>

#include <gtest/gtest.h>

#include "math/quaternion.h"
#include "math/rotation_matrix.h"

namespace qv {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

glm::dmat3 rx(double a) {
  return glm::transpose(glm::dmat3(1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a)));
}
glm::dmat3 ry(double a) {
  return glm::transpose(glm::dmat3(std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a)));
}
glm::dmat3 rz(double a) {
  return glm::transpose(glm::dmat3(std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1));
}

double max_diff(const glm::dmat3& a, const glm::dmat3& b) {
  double m = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m = std::max(m, std::abs(a[c][r] - b[c][r]));
  return m;
}

const EulerConvention kAny = *parse_euler_convention("XYZ");

TEST(GimbalPresets, EachNamedAngleLeavesTheAxisItsNameMeansFixedInThePresetsFrame) {
  // The lecture's frame: nose y, wings x, up z; the model's own (Apollo's): nose z, wings x, up y.
  for (GimbalPresetKind kind : {GimbalPresetKind::aircraft, GimbalPresetKind::apollo11}) {
    GimbalPreset p = gimbal_preset(kind, kAny);
    const bool lecture = p.frame == AxesFrame::lecture;
    const glm::dvec3 nose = lecture ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1), wings(1, 0, 0);
    const glm::dvec3 up = lecture ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
    for (int i = 0; i < 3; ++i) {
      glm::dvec3 deg(0.0);
      deg[i] = 37.0;
      glm::dquat q = euler_degrees_to_quat(deg, p.convention);
      const glm::dvec3& fixed = p.angle_names[i] == "roll" ? nose : p.angle_names[i] == "pitch" ? wings : up;
      EXPECT_LT(glm::length(q * fixed - fixed), 1e-12) << p.title << " " << p.angle_names[i];
      EXPECT_NEAR(angle_between(q, glm::dquat(1, 0, 0, 0)), 37.0 * kDeg, 1e-12);
    }
  }
  EXPECT_EQ(gimbal_preset(GimbalPresetKind::aircraft, kAny).frame, AxesFrame::lecture);
  EXPECT_EQ(gimbal_preset(GimbalPresetKind::apollo11, kAny).frame, AxesFrame::model);
}

TEST(GimbalPresets, AircraftIsTheLecturesRollPitchYawLiterally) {
  // R(r, p, y) = Rz(y) Rx(p) Ry(r), the slide's product, with the matrices written out above.
  GimbalPreset p = gimbal_preset(GimbalPresetKind::aircraft, kAny);
  ASSERT_EQ(p.angle_names[0], "roll");
  ASSERT_EQ(p.angle_names[1], "pitch");
  ASSERT_EQ(p.angle_names[2], "yaw");
  double r = 20 * kDeg, pt = -35 * kDeg, y = 110 * kDeg;
  glm::dmat3 expected = rz(y) * rx(pt) * ry(r);
  EXPECT_LT(max_diff(quat_to_matrix(euler_degrees_to_quat({20, -35, 110}, p.convention)), expected), 1e-12);
  EXPECT_EQ(slider_label(p, 0), "roll: y (nose)");
  EXPECT_EQ(slider_label(p, 1), "pitch: x (wings)");
  EXPECT_EQ(slider_label(p, 2), "yaw: z (up)");
  // Unticked, the same angles stay the same rotation; the labels say what y is on the model then.
  GimbalPreset own = gimbal_preset(GimbalPresetKind::aircraft, kAny, false);
  EXPECT_EQ(own.convention.name(), p.convention.name());
  EXPECT_EQ(slider_label(own, 0), "roll: y (up)");
}

TEST(GimbalPresets, TheSlidesSliderValuesTurn139Point15Degrees) {
  // Yaw 136, pitch 19.8, roll 12.8: the trace of Rz(136) Rx(19.8) Ry(12.8), worked out with plain Python
  // math (acos((trace - 1) / 2)), is the rotation angle 139.1526408082067 degrees; the old mapping onto
  // the model's axes, Ry(136) Rx(19.8) Rz(12.8), gave 134.77485641192354.
  GimbalPreset p = gimbal_preset(GimbalPresetKind::aircraft, kAny);
  glm::dvec3 letters = letters_from_named(p, {kLectureSliderYawDeg, kLectureSliderPitchDeg, kLectureSliderRollDeg});
  EXPECT_EQ(letters, glm::dvec3(12.8, 19.8, 136.0));  // rpy:12.8,19.8,136
  glm::dquat q = euler_degrees_to_quat(letters, p.convention);
  EXPECT_NEAR(angle_between(q, glm::dquat(1, 0, 0, 0)) / kDeg, 139.1526408082067, 1e-9);
  EXPECT_LT(max_diff(quat_to_matrix(q), rz(136 * kDeg) * rx(19.8 * kDeg) * ry(12.8 * kDeg)), 1e-12);
}

TEST(GimbalPresets, TheTableIsYawPitchRollInTheLecturesOrderForEveryNamedPreset) {
  // The slide's orientation 1: yaw 168, pitch 2.7, roll 2.8, whatever the preset's letter order.
  const glm::dvec3 named(168.0, 2.7, 2.8);
  for (GimbalPresetKind kind : {GimbalPresetKind::aircraft, GimbalPresetKind::apollo11}) {
    GimbalPreset p = gimbal_preset(kind, kAny);
    EXPECT_STREQ(p.column_titles[0], "Yaw");
    EXPECT_STREQ(p.column_titles[1], "Pitch");
    EXPECT_STREQ(p.column_titles[2], "Roll");
    const glm::dvec3 letters = letters_from_named(p, named);
    for (int k = 0; k < 3; ++k) {
      const char* name = k == 0 ? "yaw" : k == 1 ? "pitch" : "roll";
      EXPECT_EQ(p.angle_names[p.named_order[k]], name) << p.title;
      EXPECT_EQ(letters[p.named_order[k]], named[k]) << p.title;
    }
    EXPECT_EQ(named_from_letters(p, letters), named);
  }
  // Apollo's letters are roll, yaw, pitch.
  EXPECT_EQ(letters_from_named(gimbal_preset(GimbalPresetKind::apollo11, kAny), named), glm::dvec3(2.8, 168.0, 2.7));
}

TEST(GimbalPresets, TheLectureFrameTurnsTheNoseOntoYAndUpOntoZ) {
  const glm::quat b = lecture_from_model();
  EXPECT_NEAR(glm::length(b), 1.0f, 1e-6f);
  EXPECT_LT(glm::length(b * glm::vec3(0, 0, 1) - glm::vec3(0, 1, 0)), 1e-6f);   // nose
  EXPECT_LT(glm::length(b * glm::vec3(0, 1, 0) - glm::vec3(0, 0, 1)), 1e-6f);   // up
  EXPECT_LT(glm::length(b * glm::vec3(1, 0, 0) - glm::vec3(-1, 0, 0)), 1e-6f);  // wings (a rotation, no mirror)
  // Shown in that frame, the lecture's roll turns the model about its own nose.
  GimbalPreset p = gimbal_preset(GimbalPresetKind::aircraft, kAny);
  const glm::quat roll = glm::quat(euler_degrees_to_quat({40.0, 0.0, 0.0}, p.convention));
  EXPECT_LT(glm::length(roll * (b * glm::vec3(0, 0, 1)) - b * glm::vec3(0, 0, 1)), 1e-6f);
}

TEST(GimbalPresets, Apollo11HoldsCollinsPadValuesOuterRollMiddleYawInnerPitch) {
  GimbalPreset p = gimbal_preset(GimbalPresetKind::apollo11, kAny);
  ASSERT_TRUE(p.pad_deg);
  EXPECT_EQ(p.angle_names[0], "roll");
  EXPECT_EQ(std::string(p.ring_names[0]), "outer");
  EXPECT_EQ(p.angle_names[1], "yaw");
  EXPECT_EQ(std::string(p.ring_names[1]), "middle");
  EXPECT_EQ(p.angle_names[2], "pitch");
  EXPECT_EQ(std::string(p.ring_names[2]), "inner");
  // Roll 270, yaw 45, pitch 101: the CM's X (roll), Z (yaw), Y (pitch) on the model's z, y, x.
  EXPECT_EQ(*p.pad_deg, glm::dvec3(270, 45, 101));
  glm::dmat3 expected = rz(270 * kDeg) * ry(45 * kDeg) * rx(101 * kDeg);
  EXPECT_LT(max_diff(quat_to_matrix(euler_degrees_to_quat(*p.pad_deg, p.convention)), expected), 1e-12);
  // Yaw 45 is the middle gimbal: 45 degrees from its lock at 90.
  EXPECT_NEAR(gimbal_margin_rad(45 * kDeg, p.convention), 45 * kDeg, 1e-12);
}

TEST(GimbalPresets, ThePlainPresetNamesTheAnglesByPositionAndTheRingsByNesting) {
  GimbalPreset p = gimbal_preset(GimbalPresetKind::convention, *parse_euler_convention("zxy"));
  EXPECT_EQ(slider_label(p, 0), "1st: z (up)");      // in the lecture's frame
  EXPECT_EQ(std::string(p.ring_names[0]), "inner");  // extrinsic: the first turn is the innermost ring
  EXPECT_EQ(std::string(p.ring_names[2]), "outer");
}

}  // namespace
}  // namespace qv
