// orientation_input.h: the Orientation panel's typed fields, without ImGui. Each representation has a
// text form; typing one sets the orientation only when it parses to a rotation, otherwise the reason is
// returned and the orientation stays. Every form goes through parse_rotation_spec (math/rotation_spec.h),
// so the panel refuses exactly what `quatview rotation` refuses (NaN, a zero quaternion or axis, a matrix
// that is not a rotation).
//   quaternion       "w, x, y, z"                 normalised
//   axis_angle       "x, y, z, DEG"               any non-zero axis; degrees ("undefined, 0" for the
//                                                 identity, whose axis is undefined: it reads back as such)
//   rotation_vector  "x, y, z"                    radians (its length is the angle)
//   matrix           "r00, r01, r02, r10, ..."    row-major, acting on column vectors; must be a rotation
//   euler            "a, b, c"                    degrees, in the panel's convention
//   spec             any quatview rotation SPEC   e.g. "axis:0,1,0:90"
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <glm/gtc/quaternion.hpp>

#include "error/error.h"
#include "math/euler.h"

namespace qv {

enum class OrientationField { quaternion, axis_angle, rotation_vector, matrix, euler, spec };

// The unit rotation the text means, or a bad_input error with one sentence.
Expected<glm::dquat> parse_orientation_input(OrientationField field, std::string_view text,
                                             const EulerConvention& convention);

// The field's text for q (what the panel shows until the user edits it), through number_format.h: unit
// components with 6 decimals, degrees with 4, radians with 6, matrix entries with 8 (it must pass
// check_rotation's 1e-6); never "-0". parse_orientation_input of it gives q back within 3e-5 rad. The
// spec field is exact (%.17g).
std::string format_orientation_field(OrientationField field, const glm::dquat& q, const EulerConvention& convention);
// The same into `out`, reusing its storage (the panel's per-frame path).
void format_orientation_field(OrientationField field, const glm::dquat& q, const EulerConvention& convention,
                              std::string& out);

// The SPEC `quatview rotation` takes for q: "quat:w,x,y,z" of canonical(q) with %.17g.
std::string orientation_spec(const glm::dquat& q);

}  // namespace qv
