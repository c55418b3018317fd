// line_rotation_report.h: the rotation about an arbitrary line (math/rotation_about_line.h) as
// `quatview rotation about-axis` shows it: the 7-step composite with its steps, Rodrigues, the quaternion
// form and the basis form B Rx(theta) B^T, and how far apart they are. Matrices act on column vectors
// (x, y, z, 1) and print as rows; text numbers as text_number.h.
#pragma once

#include <ostream>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "json/json_writer.h"
#include "math/rotation_about_line.h"

namespace qv {

struct LineRotation {
  glm::dvec3 point{0.0};
  glm::dvec3 axis{0.0, 0.0, 1.0};  // unit
  double angle_deg = 0.0;          // as typed
  LineRotationSteps steps;
  glm::dmat4 composite{1.0}, quaternion{1.0}, rodrigues{1.0};
  AxisBasisForm basis;
  double max_difference = 0.0;  // the largest entry-wise difference of the composite from the other three
  bool finite = true;           // false when a matrix overflows a double (a huge point)
};

// All four derivations for the line through `point` along the unit `axis`, by angle_deg.
LineRotation compute_line_rotation(const glm::dvec3& point, const glm::dvec3& axis, double angle_deg);

// Keys: point, axis, angle_deg, alpha_deg, beta_deg, matrix, composite {formula, steps [{name, matrix}],
// matrix}, quaternion {formula, quat_wxyz, matrix}, rodrigues {formula, matrix}, basis_form {formula, B, M},
// max_difference.
void write_line_rotation(JsonWriter& json, const LineRotation& line);
void print_line_rotation(std::ostream& out, const LineRotation& line);

}  // namespace qv
