// rotation_subcommands.h: the subcommands of `quatview rotation`, one source file each (rotation_NAME.cpp),
// dispatched by run_rotation_command (rotation_command.h). Each takes everything after `quatview rotation`
// (args[0] is its own name) and writes a table, or one JSON object with --json; bad input is a bad_input
// Error (rotation_cli_args.h), printed by run_rotation_command as one line with exit status 2. What each
// computes lives in src/math, how it is printed in src/report.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "error/error.h"

namespace qv {

// convert SPEC [--explain]: every representation of one rotation (report/rotation_report.h); a quaternion
// typed as -q is shown as typed, with the note that it is the same rotation as q; --explain decomposes a
// typed matrix by trace and adjugate (report/rotation_explain.h).
Expected<void> rotation_convert(const std::vector<std::string>& args, std::ostream& out);

// compose SPEC SPEC... [--explain]: the product, the first SPEC applied first (R = Rn ... R2 R1); --explain
// shows p = q_B q_A as 4x4 matrices (report/rotation_explain.h).
Expected<void> rotation_compose(const std::vector<std::string>& args, std::ostream& out);

// apply SPEC x,y,z [--explain]: the rotated vector R v; --explain works the lecture's theorem
// v' = q (0, v) q* through (math/quaternion_sandwich.h, report/sandwich_report.h).
Expected<void> rotation_apply(const std::vector<std::string>& args, std::ostream& out);

// change-basis SPEC x,y,z: the lecture's link between a rotation and a change of basis. R's columns u, v, w
// are the new axes written in xyz; p_uvw = R^T p_xyz is the same point in uvw coordinates, R p a different
// point; beside them the orthogonality facts of the matrix (report/change_basis_report.h).
Expected<void> rotation_change_basis(const std::vector<std::string>& args, std::ostream& out);

// interpolate FROM TO --method M [--steps N] [--controls B C] [--long-way] [--explain]: the samples of one
// interpolation (math/interpolation_path.h), printed by report/interpolation_report.h.
Expected<void> rotation_interpolate(const std::vector<std::string>& args, std::ostream& out);

// about-axis --axis x,y,z --angle DEG [--point x,y,z]: the 4x4 rotation about a line by four derivations
// that must agree (math/rotation_about_line.h), printed by report/line_rotation_report.h.
Expected<void> rotation_about_axis(const std::vector<std::string>& args, std::ostream& out);

// flops: the exact multiply and add counts of math/rotation_ops.h (math/flop_count.h) beside the lecture's
// figures, and the floats each representation stores (math/representation_storage.h, report/flops_report.h).
Expected<void> rotation_flops(const std::vector<std::string>& args, std::ostream& out);

// quat OP OPERAND...: the algebra of H (math/quaternion_algebra.h), worked: conjugate, norm, inverse, sum,
// scale, mul of any number of factors left to right, printed by report/quaternion_algebra_report.h.
Expected<void> rotation_quat(const std::vector<std::string>& args, std::ostream& out);

}  // namespace qv
