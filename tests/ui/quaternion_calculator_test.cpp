// Tests of ui/quaternion_calculator.h: the calculator evaluates the lecture's algebra on typed tokens,
// with hand-worked values: i j k = -1, i j = k, j i = -k, (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) =
// -60 + 12i + 30j + 24k; a unit result can become the orientation, a non-unit one cannot; bad tokens are
// refused with the argument named.
#include "ui/quaternion_calculator.h"

#include <cstring>

#include <gtest/gtest.h>

#include "math/quaternion_algebra.h"

namespace qv {
namespace {

QuaternionCalculatorState with(const char* operation, const char* operands) {
  QuaternionCalculatorState s;
  const std::vector<QuaternionOperationInfo>& ops = quaternion_operations();
  for (std::size_t n = 0; n < ops.size(); ++n)
    if (std::strcmp(ops[n].name, operation) == 0) s.operation = static_cast<int>(n);
  std::strncpy(s.operands.data(), operands, s.operands.size() - 1);
  evaluate_calculator(s);
  return s;
}

TEST(QuaternionCalculator, StartsWithTheLecturesIJKAndItIsMinusOne) {
  QuaternionCalculatorState s;
  evaluate_calculator(s);
  EXPECT_FALSE(s.refused) << s.result;
  EXPECT_EQ(s.value, glm::dquat(-1, 0, 0, 0));
  EXPECT_NE(s.result.find("after 2 factors: k"), std::string::npos) << s.result;  // i j = k
  EXPECT_NE(s.result.find("= -1"), std::string::npos) << s.result;
  EXPECT_TRUE(s.unit_result);
}

TEST(QuaternionCalculator, HandWorkedProductsAndTheOtherOperations) {
  EXPECT_EQ(with("mul", "j i").value, glm::dquat(0, 0, 0, -1));  // j i = -k
  const QuaternionCalculatorState p = with("mul", "quat:1,2,3,4   quat:5,6,7,8");
  EXPECT_EQ(p.value, glm::dquat(-60, 12, 30, 24));
  EXPECT_NE(p.result.find("= -60 + 12i + 30j + 24k"), std::string::npos) << p.result;
  EXPECT_FALSE(p.unit_result);  // |q| = 70.9: not a rotation
  EXPECT_EQ(with("conjugate", "quat:1,2,3,4").value, glm::dquat(1, -2, -3, -4));
  const QuaternionCalculatorState n = with("norm", "quat:1,2,3,4");  // sqrt(30) = 5.477
  EXPECT_NEAR(n.value.w, 5.477225575051661, 1e-12);
  EXPECT_NE(n.result.find("= 5.477"), std::string::npos) << n.result;
  EXPECT_EQ(with("inverse", "quat:0,2,0,0").value, glm::dquat(0, -0.5, 0, 0));
  EXPECT_EQ(with("sum", "i j").value, glm::dquat(0, 1, 1, 0));
  EXPECT_EQ(with("scale", "2 quat:1,2,3,4").value, glm::dquat(2, 4, 6, 8));
}

TEST(QuaternionCalculator, RefusesBadTokensAndAZeroInverseNamingTheArgument) {
  const QuaternionCalculatorState bad = with("mul", "i q");
  EXPECT_TRUE(bad.refused);
  EXPECT_NE(bad.result.find("argument 2"), std::string::npos) << bad.result;
  EXPECT_FALSE(bad.unit_result);
  const QuaternionCalculatorState zero = with("inverse", "quat:0,0,0,0");
  EXPECT_TRUE(zero.refused);
  EXPECT_EQ(calculator_tokens("  i\tj  k "), (std::vector<std::string>{"i", "j", "k"}));
}

}  // namespace
}  // namespace qv
