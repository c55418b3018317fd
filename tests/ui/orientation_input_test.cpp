// Tests of ui/orientation_input.h: every field's text parses back to the orientation it shows, and a
// typed non-rotation or NaN is refused with a reason (the panel then changes nothing).
#include "ui/orientation_input.h"

#include <random>

#include <gtest/gtest.h>

#include "math/quaternion.h"
#include "math/rotation_spec.h"

namespace qv {
namespace {

const OrientationField kFields[] = {OrientationField::quaternion,      OrientationField::axis_angle,
                                    OrientationField::rotation_vector, OrientationField::matrix,
                                    OrientationField::euler,           OrientationField::spec};

TEST(OrientationInput, EveryFieldRoundTripsInEveryConvention) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n;
  for (const EulerConvention& c : all_euler_conventions()) {
    for (int i = 0; i < 10; ++i) {
      glm::dquat q = glm::normalize(glm::dquat(n(rng), n(rng), n(rng), n(rng)));
      for (OrientationField f : kFields) {
        std::string text = format_orientation_field(f, q, c);
        const Expected<glm::dquat> back = parse_orientation_input(f, text, c);
        ASSERT_TRUE(back.has_value()) << text << ": " << back.error().message;
        // %.6g: an angle of 100..180 degrees keeps 3 decimals, so each is off by up to 5e-4 deg = 8.7e-6
        // rad and three Euler angles by up to 2.6e-5 rad; the other forms are closer.
        EXPECT_LT(angle_between(*back, q), 3e-5) << c.name() << " " << text;
        if (f == OrientationField::spec) {
          EXPECT_LT(angle_between(*back, q), 1e-15);
        }
      }
    }
  }
}

TEST(OrientationInput, TheIdentitysAxisIsUndefinedAndReadsBack) {
  const EulerConvention c = *parse_euler_convention("XYZ");
  const std::string text = format_orientation_field(OrientationField::axis_angle, glm::dquat(1, 0, 0, 0), c);
  EXPECT_EQ(text.rfind("undefined, 0", 0), 0u) << text;  // not "1, 0, 0, 0": no axis exists
  const Expected<glm::dquat> back = parse_orientation_input(OrientationField::axis_angle, text, c);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(angle_between(*back, glm::dquat(1, 0, 0, 0)), 0.0);
  EXPECT_TRUE(parse_orientation_input(OrientationField::axis_angle, "undefined, 720", c).has_value());
  const Expected<glm::dquat> turn = parse_orientation_input(OrientationField::axis_angle, "undefined, 90", c);
  ASSERT_FALSE(turn.has_value());
  EXPECT_NE(turn.error().message.find("needs an axis"), std::string::npos);
  // Any other rotation keeps its axis.
  EXPECT_EQ(format_orientation_field(OrientationField::axis_angle, glm::angleAxis(0.5, glm::dvec3(0, 1, 0)), c)
                .find("undefined"),
            std::string::npos);
}

TEST(OrientationInput, ATypedMinusQKeepsItsSign) {
  // The panel shows -q as typed (with its note): the parse must not flip it to w >= 0.
  const Expected<glm::dquat> q =
      parse_orientation_input(OrientationField::quaternion, "-1, 0, 0, 0", *parse_euler_convention("XYZ"));
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(q->w, -1.0);
  EXPECT_LT(glm::dot(*q, canonical(*q)), 0.0);
}

void expect_refused(OrientationField f, const std::string& text, const std::string& reason_part) {
  const Expected<glm::dquat> r = parse_orientation_input(f, text, *parse_euler_convention("XYZ"));
  ASSERT_FALSE(r.has_value()) << text;
  EXPECT_NE(r.error().message.find(reason_part), std::string::npos) << "\"" << text << "\" gave: " << r.error().message;
}

TEST(OrientationInput, NonRotationsAndNaNAreRefusedWithTheReason) {
  expect_refused(OrientationField::quaternion, "nan, 0, 0, 0", "finite");
  expect_refused(OrientationField::quaternion, "0, 0, 0, 0", "zero quaternion");
  expect_refused(OrientationField::quaternion, "1, 0, 0", "4");
  expect_refused(OrientationField::axis_angle, "0, 0, 0, 90", "zero");
  expect_refused(OrientationField::axis_angle, "1, 0, 0, inf", "finite");
  expect_refused(OrientationField::axis_angle, "", "4 comma-separated");
  expect_refused(OrientationField::rotation_vector, "1, x, 0", "finite");
  expect_refused(OrientationField::euler, "10, 20", "3");
  // A scaled matrix is not a rotation: R R^T = 4 I.
  const Expected<glm::dquat> scaled =
      parse_orientation_input(OrientationField::matrix, "2,0,0, 0,2,0, 0,0,2", *parse_euler_convention("XYZ"));
  ASSERT_FALSE(scaled.has_value());
  EXPECT_FALSE(scaled.error().message.empty());
  // A reflection has det -1.
  EXPECT_FALSE(parse_orientation_input(OrientationField::matrix, "-1,0,0, 0,1,0, 0,0,1", *parse_euler_convention("XYZ"))
                   .has_value());
  expect_refused(OrientationField::spec, "banana", "bad rotation");
}

TEST(OrientationInput, AxisAngleTakesDegreesAndTheSpecIsExact) {
  const Expected<glm::dquat> r =
      parse_orientation_input(OrientationField::axis_angle, "0, 2, 0, 90", *parse_euler_convention("XYZ"));
  ASSERT_TRUE(r.has_value());
  EXPECT_LT(angle_between(*r, glm::angleAxis(1.5707963267948966, glm::dvec3(0, 1, 0))), 1e-15);
  glm::dquat q = glm::normalize(glm::dquat(-0.3, 0.1, 0.9, -0.2));
  Expected<ParsedRotation> back = parse_rotation_spec(orientation_spec(q));
  ASSERT_TRUE(back.has_value());
  EXPECT_LT(angle_between(back->rotation, q), 1e-15);  // %.17g: exact up to the final renormalisation
  EXPECT_GE(back->rotation.w, 0.0);                    // canonical: one text per rotation
}

}  // namespace
}  // namespace qv
