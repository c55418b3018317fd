// sandwich_report.h: `quatview rotation apply SPEC x,y,z --explain`, the lecture's theorem v' = q (0, v) q*
// worked through (math/quaternion_sandwich.h): JSON members for the `explain` object the caller opened, or
// aligned text lines. Quaternions (w, x, y, z); where the identity has no axis the split's terms are null
// (JSON) / "undefined" (text).
#pragma once

#include <ostream>

#include "json/json_writer.h"
#include "math/quaternion_sandwich.h"

namespace qv {

// Keys: formula, q, angle_deg, axis, axis_defined, pure, q_pure, q_pure_q_conj, scalar_part, split {formula,
// m, r_cross_v, across, sin_term, cos_term, sum}.
void write_sandwich_explanation(JsonWriter& json, const QuaternionSandwich& s);
void print_sandwich_explanation(std::ostream& out, const QuaternionSandwich& s);

// True when every number of s is finite (a huge vector overflows the products).
bool sandwich_is_finite(const QuaternionSandwich& s);

}  // namespace qv
