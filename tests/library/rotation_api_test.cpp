// The public quatview::rotation API (include/quatview/rotation.h) as a program sees it: hand-worked
// rotations, the conventions its header states (scalar first, a * b is b first, Euler letters), the
// Result errors, and that nothing it makes is NaN.
#include <quatview/rotation.h>

#include <cmath>
#include <limits>
#include <optional>

#include <gtest/gtest.h>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
double deg(double d) { return d * kPi / 180.0; }

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

void expect_unit(const qv::Rotation& r) {
  const glm::dquat q = r.quat();
  ASSERT_TRUE(std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z));
  EXPECT_NEAR(glm::length(q), 1.0, 1e-15);
}

TEST(RotationApi, QuarterTurnAboutZTakesXToY) {
  const qv::Rotation r = qv::Rotation::from_axis_angle({0, 0, 5}, kPi / 2);  // any axis length
  expect_near(r.apply({1, 0, 0}), {0, 1, 0});
  const std::array<double, 4> wxyz = r.wxyz();  // scalar first: (cos 45, 0, 0, sin 45)
  EXPECT_NEAR(wxyz[0], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(wxyz[3], std::sqrt(0.5), 1e-15);
  EXPECT_EQ(wxyz[1], 0.0);
  EXPECT_EQ(wxyz[2], 0.0);
  EXPECT_EQ(qv::Rotation::from_wxyz(wxyz).quat(), r.quat());
}

TEST(RotationApi, ProductAppliesTheRightFactorFirst) {
  const qv::Rotation x90 = qv::Rotation::from_axis_angle({1, 0, 0}, kPi / 2);
  const qv::Rotation z90 = qv::Rotation::from_axis_angle({0, 0, 1}, kPi / 2);
  // z90 * x90: x first (y -> z), then z (z stays); x90 * z90: z first (y -> -x), then x (-x stays).
  expect_near((z90 * x90).apply({0, 1, 0}), {0, 0, 1});
  expect_near((x90 * z90).apply({0, 1, 0}), {-1, 0, 0});
  EXPECT_LT((x90 * x90.inverse()).angle_to(qv::Rotation()), 1e-15);
}

TEST(RotationApi, EveryRepresentationOfOneRotation) {
  const qv::Rotation r = qv::Rotation::from_axis_angle({0, 0, 1}, deg(90));
  const qv::Rotation::AxisAngle a = r.axis_angle();
  expect_near(a.axis, {0, 0, 1});
  EXPECT_NEAR(a.angle_rad, kPi / 2, 1e-15);
  expect_near(r.rotation_vector(), {0, 0, kPi / 2});
  const glm::dmat3 m = r.matrix();  // columns are the images of x, y, z
  expect_near(m[0], {0, 1, 0});
  expect_near(m[1], {-1, 0, 0});
  expect_near(m[2], {0, 0, 1});
  const qv::Result<qv::Rotation> back = qv::Rotation::from_matrix(m);
  ASSERT_TRUE(back) << back.error();
  EXPECT_LT(back->angle_to(r), 1e-15);
  EXPECT_LT(qv::Rotation::from_rotation_vector({0, 0, kPi / 2}).angle_to(r), 1e-15);
}

TEST(RotationApi, EulerLettersNameTheAxesInTheOrderApplied) {
  // The roll/pitch/yaw matrix R = Rz(yaw) Rx(pitch) Ry(roll) is "yxz" with (roll, pitch, yaw).
  const double roll = deg(10), pitch = deg(20), yaw = deg(30);
  const qv::Rotation composed = qv::Rotation::from_axis_angle({0, 0, 1}, yaw) *
                                qv::Rotation::from_axis_angle({1, 0, 0}, pitch) *
                                qv::Rotation::from_axis_angle({0, 1, 0}, roll);
  const qv::Result<qv::Rotation> extrinsic = qv::Rotation::from_euler("yxz", {roll, pitch, yaw});
  const qv::Result<qv::Rotation> intrinsic = qv::Rotation::from_euler_deg("ZXY", {30, 20, 10});
  ASSERT_TRUE(extrinsic && intrinsic);
  EXPECT_LT(extrinsic->angle_to(composed), 1e-15);
  EXPECT_LT(intrinsic->angle_to(composed), 1e-15);
  const qv::Result<qv::Rotation::Euler> angles = composed.euler("yxz");
  ASSERT_TRUE(angles);
  expect_near(angles->angles_rad, {roll, pitch, yaw});
  EXPECT_FALSE(angles->gimbal_lock);
}

TEST(RotationApi, GimbalLockIsReported) {
  const qv::Result<qv::Rotation> locked = qv::Rotation::from_euler_deg("ZYX", {30, 90, 10});
  ASSERT_TRUE(locked);
  const qv::Result<qv::Rotation::Euler> angles = locked->euler("ZYX");
  ASSERT_TRUE(angles);
  EXPECT_TRUE(angles->gimbal_lock);
  EXPECT_LT(qv::Rotation::from_euler("ZYX", angles->angles_rad)->angle_to(*locked), 1e-12);
}

TEST(RotationApi, TheTwentyFourConventions) {
  const std::vector<std::string> names = qv::euler_conventions();
  ASSERT_EQ(names.size(), 24u);
  EXPECT_EQ(names.front(), "XYZ");
  EXPECT_EQ(names[12], "xyz");
  EXPECT_EQ(names.back(), "zyz");
  const qv::Rotation r = qv::Rotation::from_axis_angle({1, 2, 3}, 1.0);
  for (const std::string& name : names) {
    const qv::Result<qv::Rotation::Euler> angles = r.euler(name);
    ASSERT_TRUE(angles) << name;
    EXPECT_LT(qv::Rotation::from_euler(name, angles->angles_rad)->angle_to(r), 1e-14) << name;
  }
}

TEST(RotationApi, BadInputIsAResultWithASentence) {
  const qv::Result<qv::Rotation> zero_axis = qv::Rotation::parse("axis:0,0,0:5");
  EXPECT_FALSE(zero_axis);
  EXPECT_NE(zero_axis.error().find("axis:0,0,0:5"), std::string::npos) << zero_axis.error();
  EXPECT_THROW(zero_axis.value(), std::bad_optional_access);
  const qv::Result<qv::Rotation> reflection = qv::Rotation::from_matrix(glm::dmat3(1, 0, 0, 0, 1, 0, 0, 0, -1));
  EXPECT_FALSE(reflection);
  EXPECT_NE(reflection.error().find("not a rotation"), std::string::npos) << reflection.error();
  const qv::Result<qv::Rotation> bad_convention = qv::Rotation::from_euler("XXY", {0, 0, 0});
  EXPECT_FALSE(bad_convention);
  EXPECT_NE(bad_convention.error().find("XXY"), std::string::npos) << bad_convention.error();
  EXPECT_FALSE(qv::Rotation().euler("xYz"));
}

TEST(RotationApi, SpecRoundTripsExactly) {
  for (const char* spec : {"axis:1,2,3:40", "euler:zxz:10,170,-35", "rpy:5,-80,300", "quat:0.1,0.2,0.3,0.4"}) {
    const qv::Result<qv::Rotation> r = qv::Rotation::parse(spec);
    ASSERT_TRUE(r) << r.error();
    expect_unit(*r);
    const qv::Result<qv::Rotation> again = qv::Rotation::parse(r->spec());
    ASSERT_TRUE(again) << r->spec();
    EXPECT_EQ(again->quat(), r->quat()) << spec;
  }
}

TEST(RotationApi, NeverNaN) {
  expect_unit(qv::Rotation::from_quat(glm::dquat(kNan, 0, 0, 0)));
  expect_unit(qv::Rotation::from_quat(glm::dquat(0, 0, 0, 0)));
  expect_unit(qv::Rotation::from_axis_angle({0, 0, 0}, 1.0));
  expect_unit(qv::Rotation::from_axis_angle({1, 0, 0}, kNan));
  expect_unit(qv::Rotation::from_rotation_vector({kNan, 0, 0}));
  expect_unit(*qv::Rotation::from_euler("XYZ", {kNan, 1, 2}));
  const qv::Rotation a, b = qv::Rotation::from_axis_angle({0, 1, 0}, 2.0);
  expect_unit(qv::slerp(a, b, kNan));
  expect_unit(qv::nlerp(a, b, kNan));
  EXPECT_EQ(qv::Rotation::from_quat(glm::dquat(kNan, 0, 0, 0)).angle_to(qv::Rotation()), 0.0);
  EXPECT_EQ(qv::rotation_about_line({kNan, 0, 0}, {0, 0, 1}, 1.0), glm::dmat4(1.0));
  EXPECT_EQ(qv::rotation_about_line({1, 0, 0}, {0, 0, 0}, 1.0), glm::dmat4(1.0));
}

TEST(RotationApi, SlerpTurnsEvenlyNlerpDoesNot) {
  const qv::Rotation a, b = qv::Rotation::from_axis_angle({0, 0, 1}, deg(90));
  EXPECT_NEAR(qv::slerp(a, b, 0.25).angle_to(a), deg(22.5), 1e-14);
  EXPECT_NEAR(qv::slerp(a, b, 0.5).angle_to(a), deg(45), 1e-14);
  // nlerp at 1/4: (3/4 + cos 45 / 4, 0, 0, sin 45 / 4) normalised, an angle of 2 atan2(s / 4, 3/4 + c / 4).
  const double c = std::sqrt(0.5);
  EXPECT_NEAR(qv::nlerp(a, b, 0.25).angle_to(a), 2 * std::atan2(c / 4, 0.75 + c / 4), 1e-14);
  EXPECT_NEAR(qv::nlerp(a, b, 0.5).angle_to(a), deg(45), 1e-14);  // the middle is the same
  // Shorter arc: -b is the same rotation, and the path still turns 45 degrees to the middle.
  const qv::Rotation minus_b = qv::Rotation::from_quat(-b.quat());
  EXPECT_NEAR(qv::slerp(a, minus_b, 0.5).angle_to(a), deg(45), 1e-14);
}

TEST(RotationApi, BezierPassesThroughItsEnds) {
  const qv::Rotation q0, q1 = qv::Rotation::from_axis_angle({1, 0, 0}, 0.5),
                         q2 = qv::Rotation::from_axis_angle({0, 1, 0}, 1.0),
                         q3 = qv::Rotation::from_axis_angle({0, 0, 1}, 1.5);
  EXPECT_LT(qv::bezier(q0, q1, q2, q3, 0.0).angle_to(q0), 1e-14);
  EXPECT_LT(qv::bezier(q0, q1, q2, q3, 1.0).angle_to(q3), 1e-14);
  // All four controls the same: the curve stays there.
  EXPECT_LT(qv::bezier(q2, q2, q2, q2, 0.3).angle_to(q2), 1e-14);
}

TEST(RotationApi, RotationAboutALineKeepsTheLineFixed) {
  const glm::dmat4 m = qv::rotation_about_line({1, 0, 0}, {0, 0, 2}, deg(90));
  const glm::dvec4 moved = m * glm::dvec4(2, 0, 0, 1);  // one unit right of the line: a quarter turn up
  expect_near(glm::dvec3(moved), {1, 1, 0});
  expect_near(glm::dvec3(m * glm::dvec4(1, 0, 7, 1)), {1, 0, 7});  // on the line
}

}  // namespace
