// quaternion_algebra.h: the algebra of all quaternions H, not only the unit ones that are rotations, as the
// lecture (G. Zachmann, "Rotationen", Computer-Graphik I, University of Bremen) defines it: sum, scaling,
// the Hamilton product (i^2 = j^2 = k^2 = ijk = -1, ij = k = -ji), conjugate q* = w - xi - yj - zk, norm
// |q| = sqrt(q q*), inverse q^-1 = q* / |q|^2. GLM does the arithmetic (glm::dquat, stored and constructed
// (w, x, y, z)); this file adds the text form of a factor, the checks (a zero quaternion has no inverse,
// no result may overflow) and one table of operations that the command line (`quatview rotation quat`) and
// the Orientation panel's calculator both evaluate, so they cannot disagree.
// Factor tokens: 1, i, j, k, -1, -i, -j, -k, or quat:w,x,y,z (any finite values, not normalised).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "error/error.h"

namespace qv {

// A factor token as above, or a bad_input error naming `what` (e.g. "argument 2"):
// "argument 2 \"quat:1,x\": \"x\" is not a finite number".
Expected<glm::dquat> parse_quaternion_factor(std::string_view token, const std::string& what);

// |q|, scaled by the largest component first, so that 1e200 neither overflows nor 1e-200 underflows.
double quaternion_norm(const glm::dquat& q);

// q* / |q|^2, or a bad_input error naming `what` for a zero quaternion (or one whose inverse overflows).
Expected<glm::dquat> quaternion_inverse(const glm::dquat& q, const std::string& what);

// The Hamilton product f[0] f[1] ... f[n-1], multiplied left to right as written; 1 for no factors.
glm::dquat hamilton_product(const std::vector<glm::dquat>& factors);

// q itself when it is a rotation (|q| within 1e-6 of 1, the tolerance matrices get too); otherwise a bad_input
// error naming `what` and the norm. For results of the algebra that are about to be used as an orientation.
Expected<glm::dquat> require_unit_quaternion(const glm::dquat& q, const std::string& what);

enum class QuaternionOperation { conjugate, norm, inverse, sum, scale, mul };

// One row per operation: what the command line calls it, what it takes, the lecture's formula.
struct QuaternionOperationInfo {
  QuaternionOperation operation;
  const char* name;      // "mul"
  const char* operands;  // "Q Q..." as the usage shows it
  const char* formula;   // "q1 q2 ... qn, the Hamilton product, left to right"
  int min_operands;
  int max_operands;  // -1: any number
};
const std::vector<QuaternionOperationInfo>& quaternion_operations();
const QuaternionOperationInfo* find_quaternion_operation(std::string_view name);

// The evaluated operation. `value` is the quaternion result; for norm it is (|q|, 0, 0, 0) and is_scalar is
// set. For mul, `partial_products` holds f[0], f[0] f[1], ..., the running product after each factor.
struct QuaternionResult {
  glm::dquat value{1.0, 0.0, 0.0, 0.0};
  bool is_scalar = false;
  std::vector<glm::dquat> operands;          // as parsed (scale: the quaternion; the factor is `scalar`)
  double scalar = 1.0;                       // scale's factor
  std::vector<glm::dquat> partial_products;  // mul only
};

// Evaluates `info` on the operand texts (scale: a number, then one quaternion token; the others: quaternion
// tokens). Errors name the operand by position ("argument 2 ...") or the operation; no result is ever
// NaN or infinite (an overflowing result is an error).
Expected<QuaternionResult> evaluate_quaternion_operation(const QuaternionOperationInfo& info,
                                                         const std::vector<std::string>& operands);

// How a quaternion is written back: "1", "-k", "i" for the eight units, otherwise "w + xi + yj + zk" is
// left to the printer; this returns the unit's token or an empty string.
std::string unit_quaternion_token(const glm::dquat& q);

}  // namespace qv
