// The lecture's quaternion algebra (G. Zachmann, "Rotationen"), checked against values worked by hand from
// its axioms i^2 = j^2 = k^2 = ijk = -1 and its product formula, not against the code's own output.
#include "math/quaternion_algebra.h"

#include <cmath>

#include <gtest/gtest.h>

#include "random_rotations.h"

namespace qv {
namespace {

const glm::dquat kOne(1, 0, 0, 0), kI(0, 1, 0, 0), kJ(0, 0, 1, 0), kK(0, 0, 0, 1);

glm::dquat product_of(std::vector<glm::dquat> factors) { return hamilton_product(factors); }

void expect_quat_eq(const glm::dquat& actual, const glm::dquat& expected, double tolerance = 0.0) {
  EXPECT_NEAR(actual.w, expected.w, tolerance);
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

Expected<QuaternionResult> evaluate(const char* operation, std::vector<std::string> operands) {
  const QuaternionOperationInfo* info = find_quaternion_operation(operation);
  EXPECT_TRUE(info) << operation;
  if (!info) return fail(ErrorKind::bad_input, "no such operation");
  return evaluate_quaternion_operation(*info, operands);
}

TEST(QuaternionAlgebra, TheSlidesAxiomsAndRules) {
  // i^2 = j^2 = k^2 = ijk = -1
  expect_quat_eq(product_of({kI, kI}), -kOne);
  expect_quat_eq(product_of({kJ, kJ}), -kOne);
  expect_quat_eq(product_of({kK, kK}), -kOne);
  expect_quat_eq(product_of({kI, kJ, kK}), -kOne);
  // ij = -ji = k, jk = -kj = i, ki = -ik = j
  expect_quat_eq(product_of({kI, kJ}), kK);
  expect_quat_eq(product_of({kJ, kI}), -kK);
  expect_quat_eq(product_of({kJ, kK}), kI);
  expect_quat_eq(product_of({kK, kJ}), -kI);
  expect_quat_eq(product_of({kK, kI}), kJ);
  expect_quat_eq(product_of({kI, kK}), -kJ);
  expect_quat_eq(product_of({}), kOne);
}

TEST(QuaternionAlgebra, ProductFollowsTheSlidesFormula) {
  // (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k), by hand from the slide's formula:
  // w = 1*5 - 2*6 - 3*7 - 4*8 = -60, x = 1*6 + 5*2 + 3*8 - 4*7 = 12, y = 1*7 + 5*3 + 4*6 - 2*8 = 30,
  // z = 1*8 + 5*4 + 2*7 - 3*6 = 24.
  expect_quat_eq(product_of({glm::dquat(1, 2, 3, 4), glm::dquat(5, 6, 7, 8)}), glm::dquat(-60, 12, 30, 24));
  // Swapped: only the cross-product terms change sign: (-60, 20, 14, 32).
  expect_quat_eq(product_of({glm::dquat(5, 6, 7, 8), glm::dquat(1, 2, 3, 4)}), glm::dquat(-60, 20, 14, 32));
}

TEST(QuaternionAlgebra, ProductIsAssociativeNotCommutative) {
  auto q = test::random_rotations(30, 7);
  for (int n = 0; n + 2 < 30; n += 3) {
    glm::dquat p = q[n] * 2.0, r = q[n + 1] * 0.5, s = q[n + 2];
    glm::dquat left = product_of({product_of({p, r}), s}), right = product_of({p, product_of({r, s})});
    expect_quat_eq(left, right, 1e-14);
    // p r - r p = 2 (0, v_p x v_r): the commutator is the cross product of the vector parts.
    glm::dquat commutator = product_of({p, r}) - product_of({r, p});
    glm::dvec3 cross = 2.0 * glm::cross(glm::dvec3(p.x, p.y, p.z), glm::dvec3(r.x, r.y, r.z));
    expect_quat_eq(commutator, glm::dquat(0, cross.x, cross.y, cross.z), 1e-14);
  }
}

TEST(QuaternionAlgebra, ConjugateNormInverseOfANonUnitQuaternion) {
  Expected<QuaternionResult> conjugate = evaluate("conjugate", {"quat:1,2,3,4"});
  ASSERT_TRUE(conjugate) << conjugate.error().message;
  expect_quat_eq(conjugate->value, glm::dquat(1, -2, -3, -4));
  Expected<QuaternionResult> norm = evaluate("norm", {"quat:1,2,3,4"});
  ASSERT_TRUE(norm);
  EXPECT_TRUE(norm->is_scalar);
  EXPECT_DOUBLE_EQ(norm->value.w, std::sqrt(30.0));  // 1 + 4 + 9 + 16
  Expected<QuaternionResult> inverse = evaluate("inverse", {"quat:1,2,3,4"});
  ASSERT_TRUE(inverse);
  expect_quat_eq(inverse->value, glm::dquat(1.0 / 30, -2.0 / 30, -3.0 / 30, -4.0 / 30), 1e-16);
  // q q^-1 = q^-1 q = 1, and |q|^2 = q q*.
  expect_quat_eq(product_of({glm::dquat(1, 2, 3, 4), inverse->value}), kOne, 1e-15);
  expect_quat_eq(product_of({inverse->value, glm::dquat(1, 2, 3, 4)}), kOne, 1e-15);
  expect_quat_eq(product_of({glm::dquat(1, 2, 3, 4), conjugate->value}), glm::dquat(30, 0, 0, 0));
  // A unit quaternion's inverse is its conjugate: i^-1 = -i.
  Expected<QuaternionResult> i_inverse = evaluate("inverse", {"i"});
  ASSERT_TRUE(i_inverse);
  expect_quat_eq(i_inverse->value, -kI);
}

TEST(QuaternionAlgebra, NormAndInverseAtTheEndsOfTheDoubleRange) {
  EXPECT_DOUBLE_EQ(quaternion_norm(glm::dquat(3e200, 4e200, 0, 0)), 5e200);
  EXPECT_DOUBLE_EQ(quaternion_norm(glm::dquat(0, 0, 3e-200, 4e-200)), 5e-200);
  Expected<glm::dquat> inverse = quaternion_inverse(glm::dquat(0, 0, 0, 1e-200), "q");
  ASSERT_TRUE(inverse);
  EXPECT_DOUBLE_EQ(inverse->z, -1e200);
  Expected<glm::dquat> overflow = quaternion_inverse(glm::dquat(0, 0, 0, 1e-320), "argument 1");
  ASSERT_FALSE(overflow);
  EXPECT_NE(overflow.error().message.find("argument 1"), std::string::npos);
}

TEST(QuaternionAlgebra, SumScaleAndTheRunningProduct) {
  Expected<QuaternionResult> sum = evaluate("sum", {"quat:1,2,3,4", "quat:5,6,7,8", "-1"});
  ASSERT_TRUE(sum);
  expect_quat_eq(sum->value, glm::dquat(5, 8, 10, 12));
  Expected<QuaternionResult> scale = evaluate("scale", {"2.5", "quat:1,2,3,4"});
  ASSERT_TRUE(scale);
  expect_quat_eq(scale->value, glm::dquat(2.5, 5, 7.5, 10));
  Expected<QuaternionResult> mul = evaluate("mul", {"i", "j", "k"});
  ASSERT_TRUE(mul);
  expect_quat_eq(mul->value, -kOne);
  ASSERT_EQ(mul->partial_products.size(), 3u);
  expect_quat_eq(mul->partial_products[0], kI);
  expect_quat_eq(mul->partial_products[1], kK);  // i j = k
  expect_quat_eq(mul->partial_products[2], -kOne);
  EXPECT_EQ(unit_quaternion_token(mul->value), "-1");
  EXPECT_EQ(unit_quaternion_token(mul->partial_products[1]), "k");
  EXPECT_EQ(unit_quaternion_token(glm::dquat(0.5, 0.5, 0.5, 0.5)), "");
}

TEST(QuaternionAlgebra, EveryTokenParses) {
  const std::pair<const char*, glm::dquat> tokens[] = {{"1", kOne},   {"i", kI},   {"j", kJ},   {"k", kK},
                                                       {"-1", -kOne}, {"-i", -kI}, {"-j", -kJ}, {"-k", -kK}};
  for (const auto& [token, value] : tokens) {
    Expected<glm::dquat> q = parse_quaternion_factor(token, "argument 1");
    ASSERT_TRUE(q) << token;
    expect_quat_eq(*q, value);
  }
  Expected<glm::dquat> typed = parse_quaternion_factor("quat:0,0,0,2", "argument 1");
  ASSERT_TRUE(typed);
  expect_quat_eq(*typed, glm::dquat(0, 0, 0, 2));  // not normalised
}

TEST(QuaternionAlgebra, BadOperandsNameTheArgument) {
  for (const std::vector<std::string>& operands :
       std::vector<std::vector<std::string>>{{"i", "quat:1,2"}, {"i", "l"}, {"j", "quat:nan,0,0,0"}, {"k", "2"}}) {
    Expected<QuaternionResult> r = evaluate("mul", operands);
    ASSERT_FALSE(r) << operands[1];
    EXPECT_EQ(r.error().message.rfind("argument 2 \"", 0), 0u) << r.error().message;
    EXPECT_EQ(r.error().message.find('\n'), std::string::npos);
  }
  Expected<QuaternionResult> zero = evaluate("inverse", {"quat:0,0,0,0"});
  ASSERT_FALSE(zero);
  EXPECT_EQ(zero.error().message, "argument 1 is the zero quaternion, which has no inverse");
  Expected<QuaternionResult> factor = evaluate("scale", {"two", "i"});
  ASSERT_FALSE(factor);
  EXPECT_EQ(factor.error().message.rfind("argument 1 \"two\"", 0), 0u);
  EXPECT_FALSE(evaluate("conjugate", {"i", "j"}));
  EXPECT_FALSE(evaluate("sum", {"i"}));
  EXPECT_FALSE(find_quaternion_operation("divide"));
}

TEST(QuaternionAlgebra, OverflowingResultsAreErrorsNotInfinities) {
  for (const char* operation : {"mul", "sum"}) {
    Expected<QuaternionResult> r = evaluate(operation, {"quat:1e308,0,0,0", "quat:1e308,0,0,0"});
    ASSERT_FALSE(r) << operation;
    EXPECT_NE(r.error().message.find("overflows"), std::string::npos);
  }
  EXPECT_FALSE(evaluate("scale", {"1e300", "quat:1e300,0,0,0"}));
  EXPECT_FALSE(evaluate("norm", {"quat:1e308,1e308,1e308,1e308"}));
  // inf * 0 would be NaN: an overflowed running product stops there.
  EXPECT_FALSE(evaluate("mul", {"quat:1e308,0,0,0", "quat:1e308,0,0,0", "quat:0,0,0,0"}));
}

TEST(QuaternionAlgebra, OnlyAUnitQuaternionIsARotation) {
  EXPECT_TRUE(require_unit_quaternion(glm::dquat(0, 0, 0.6, 0.8), "q"));
  Expected<glm::dquat> two = require_unit_quaternion(glm::dquat(2, 0, 0, 0), "the result");
  ASSERT_FALSE(two);
  EXPECT_EQ(two.error().message, "the result has norm 2, not 1 within 1e-06: only a unit quaternion is a rotation");
  EXPECT_FALSE(require_unit_quaternion(glm::dquat(0, 0, 0, 0), "q"));
}

}  // namespace
}  // namespace qv
