// rotation_report.h: one rotation in every representation, as JSON members or as a text table. Shared by
// `quatview rotation` and the viewer's STATE.json, so the keys are one contract:
//   quat_wxyz    [w, x, y, z], the canonical sign (w >= 0)
//   axis         unit [x, y, z]; null for the identity, where the axis is undefined (axis_defined false)
//   axis_defined false exactly for the identity (math/axis_angle.h, rotation_axis_defined)
//   angle_deg    in [0, 180]
//   rotvec       axis * angle, radians
//   matrix       3 rows of 3, row-major, acting on column vectors (v' = R v)
//   euler        {"XYZ": [a, b, c], ...}: all 24 conventions of math/euler.h, degrees
//   gimbal_lock  {"XYZ": false, ...}: the same 24 keys; true where the middle angle is singular and the
//                third angle was set to 0
//   gimbal_margin_deg  {"XYZ": 71.4, ...}: the same 24 keys; degrees from the middle angle to its singular
//                value (90 - |middle| for Tait-Bryan, min(middle, 180 - middle) for proper), 0 at lock
//   rpy, ypr     {"roll": r, "pitch": p, "yaw": y, "convention": "yxz", "formula": ..., "gimbal_lock": b,
//                "gimbal_margin_deg": m}: the named conventions of math/named_euler.h, degrees
//   checks       {"quat_norm": |q|, "orthogonality_error": ||R R^T - I|| (Frobenius), "det": det R}
// JSON numbers are %.17g, so they parse back to the same doubles; the text table rounds them
// (text_number.h). Never a NaN: a non-finite or zero input
// quaternion is reported as the identity (callers validate user input before this).
#pragma once

#include <ostream>

#include <glm/gtc/quaternion.hpp>

#include "json/json_writer.h"

namespace qv {

// Writes the members above into the object the caller has opened.
void write_rotation_report(JsonWriter& json, const glm::dquat& q);

// The same content as an aligned text table, one representation per line (matrix: three lines).
void write_rotation_table(std::ostream& out, const glm::dquat& q);

// A unit quaternion as typed when it is not the canonical sign: -q of the report's quat_wxyz, the same
// rotation (the unit quaternions cover the rotations twice). JSON: typed_quat_wxyz and typed_note.
void write_typed_quaternion(JsonWriter& json, const glm::dquat& typed);
void print_typed_quaternion(std::ostream& out, const glm::dquat& typed);

}  // namespace qv
