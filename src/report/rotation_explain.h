// rotation_explain.h: the lecture's (G. Zachmann, "Rotationen", Computer-Graphik I, University of Bremen)
// working, shown step by step for `quatview rotation ... --explain`:
//   - a matrix decomposed into axis + angle by the trace and the adjugate of R - I
//     (math/rotation_matrix.h, decompose_rotation_matrix);
//   - a quaternion product p = q_B q_A as 4x4 matrices on column vectors (w, x, y, z), p = L(q_B) q_A =
//     R(q_A) q_B (math/quaternion.h), and the swapped product q_A q_B beside it, neither canonicalised, so
//     that q1 q2 != q2 q1 shows.
// JSON writers add members to the object the caller opened; text printers write aligned lines.
#pragma once

#include <ostream>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "json/json_writer.h"

namespace qv {

// Keys: trace, cos_theta, sin_theta, angle_deg, acos_angle_deg, r_minus_i, adjugate, adjugate_columns,
// column, adjugate_axis, adjugate_axis_defined, skew_axis, skew_axis_defined, axis, axis_defined, axis_from,
// axis_note, quaternion_route {angle_deg, axis, axis_defined, angle_difference_deg}. An axis that does not
// exist (the skew part at 180 degrees, everything at the identity) is null beside its _defined false.
void write_trace_explanation(JsonWriter& json, const glm::dmat3& r);
void print_trace_explanation(std::ostream& out, const glm::dmat3& r);

// a is applied first. Keys: order, q_a, q_b, product (raw q_B q_A), left_matrix (L(q_B)), right_matrix
// (R(q_A)), swapped {order, quat_wxyz, axis, axis_defined, angle_deg}, angle_between_deg (the rotations q_B q_A and
// q_A q_B; 0 when they commute).
void write_product_explanation(JsonWriter& json, const glm::dquat& a, const glm::dquat& b);
void print_product_explanation(std::ostream& out, const glm::dquat& a, const glm::dquat& b);

}  // namespace qv
