#include "cli/rotation_command.h"

#include <algorithm>

#include "cli/rotation_cli_args.h"
#include "cli/rotation_subcommands.h"
#include "text/printable.h"

namespace qv {

const char* rotation_usage() {
  return R"(usage: quatview rotation COMMAND ... [--json]

  convert SPEC [--explain]       every representation of one rotation; --explain (matrix: and basis:
                                 only) shows the decomposition by the trace and the adjugate of R - I
  compose SPEC SPEC... [--explain]
                                 the product; the first SPEC is applied first (R = Rn ... R2 R1);
                                 --explain (two SPECs) shows p = q_B q_A as 4x4 matrices and q_A q_B
  apply SPEC x,y,z [--explain]   the rotated vector R v; --explain works v' = q (0, v) q* through: the
                                 pure quaternion (0, v), q (0, v), then q (0, v) q* with scalar part 0,
                                 and the slide's split v' = m + sin(phi) r x v + cos(phi) (v - m)
  change-basis SPEC x,y,z        the point in the rotated axes' coordinates, R^T p (and R p beside it)
  interpolate FROM TO --method euler:SEQ|rpy|ypr|matrix|nlerp|slerp|bezier [--controls B C] [--steps N]
                                 [--long-way] [--explain]: N + 1 samples at t = 0, 1/N, ..., 1 (N
                                 defaults to 10), with the angle travelled and the angular speed; the
                                 quaternions keep their sign along the path (q and -q are the same
                                 rotation); Euler triples typed in the method's convention are lerped as
                                 typed; bezier needs the two middle controls; slerp says which arc it
                                 took, --long-way takes the literal arc to TO (the long way when
                                 q1 . q2 < 0); --explain (slerp, nlerp) shows q1 . q2, theta = acos of
                                 it (half the rotation angle), slerp's weights or nlerp's unnormalised
                                 length per sample
  about-axis --axis x,y,z --angle DEG [--point x,y,z]
                                 the 4x4 rotation about the line through the point (default the origin),
                                 by the 7-step composite, Rodrigues, the quaternion form and B Rx B^T
  flops                          multiplies and adds of each rotation operation, counted, and the floats
                                 each representation stores
  quat OP Q...                   the algebra of quaternions, any length: conjugate Q, norm Q, inverse Q,
                                 sum Q Q..., scale S Q, mul Q Q... (the Hamilton product, left to right:
                                 mul i j k = -1); Q is 1, i, j, k, -1, -i, -j, -k or quat:w,x,y,z

SPEC (degrees at the edges, radians only in rotvec; degrees are reduced exactly mod 360):
  quat:w,x,y,z                   normalised; scalar first; typed as -q (w < 0) it is shown as typed
                                 beside the canonical q, the same rotation
  axis:x,y,z:DEG                 right-handed
  rotvec:x,y,z                   axis * angle in radians
  euler:SEQ:a,b,c                SEQ: three of X,Y,Z (neighbours differ); uppercase intrinsic (about the
                                 turned axes, R = R1 R2 R3), lowercase extrinsic (about fixed axes,
                                 R = R3 R2 R1); angles in degrees, in letter order
  rpy:ROLL,PITCH,YAW             R = Rz(yaw) Rx(pitch) Ry(roll) (= euler:yxz)
  ypr:YAW,PITCH,ROLL             R = Rz(yaw) Ry(pitch) Rx(roll), aerospace Z-Y-X (= euler:ZYX)
  matrix:r00,r01,...,r22         row-major, acting on column vectors; must be a rotation within 1e-6
  basis:u1,u2,u3;v1,v2,v3;w1,w2,w3   the images of x, y, z (the matrix's columns)

Text output rounds to 12 significant digits (below 1e-12 is 0, never -0) and says "undefined" where
a quantity is (the identity's axis); --json prints one JSON object with full precision, undefined
quantities as null beside "axis_defined": false. Exit status: 0 ok, 2 bad input (one line on stderr),
3 standard output could not be written.
See docs/rotation.md.
)";
}

int run_rotation_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    err << rotation_usage();
    return 2;
  }
  if (std::find(args.begin(), args.end(), "--help") != args.end() ||
      std::find(args.begin(), args.end(), "-h") != args.end()) {
    out << rotation_usage();
    return 0;
  }
  const std::string& command = args[0];
  const auto run = [&]() -> Expected<void> {
    if (command == "convert") return rotation_convert(args, out);
    if (command == "compose") return rotation_compose(args, out);
    if (command == "apply") return rotation_apply(args, out);
    if (command == "change-basis") return rotation_change_basis(args, out);
    if (command == "interpolate") return rotation_interpolate(args, out);
    if (command == "about-axis") return rotation_about_axis(args, out);
    if (command == "flops") return rotation_flops(args, out);
    if (command == "quat") return rotation_quat(args, out);
    return usage_error("unknown command '" + printable(command, 80) +
                       "' (convert, compose, apply, change-basis, interpolate, about-axis, flops, quat; see --help)");
  };
  if (const Expected<void> done = run(); !done) {
    err << "quatview rotation: " << printable(done.error().message, 1024) << "\n";
    return exit_code_of(done.error().kind);
  }
  return 0;
}

}  // namespace qv
