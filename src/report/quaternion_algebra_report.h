// quaternion_algebra_report.h: `quatview rotation quat OP ...` (math/quaternion_algebra.h) as JSON members
// or text lines. Quaternions are written (w, x, y, z) and, in text, also in the lecture's form
// w + xi + yj + zk ("-60 + 12i + 30j + 24k", "-1", "k"), numbers rounded as text_number.h.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "json/json_writer.h"
#include "math/quaternion_algebra.h"

namespace qv {

// "w + xi + yj + zk" with zero terms left out, unit coefficients written bare: "k", "-1", "0.5 - 0.5j".
std::string algebraic_form(const glm::dquat& q);

// Keys: operation, formula, operands ([w, x, y, z] each), scalar (scale), partial_products (mul), result
// ([w, x, y, z]; norm: [|q|, 0, 0, 0]), is_scalar.
void write_quaternion_result(JsonWriter& json, const QuaternionOperationInfo& info, const QuaternionResult& result);
void print_quaternion_result(std::ostream& out, const QuaternionOperationInfo& info,
                             const std::vector<std::string>& operands, const QuaternionResult& result);

}  // namespace qv
