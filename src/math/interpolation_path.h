// interpolation_path.h: one interpolation between two orientations, sampled with everything needed to show
// it (what `quatview rotation interpolate` prints): the samples of interpolation.h's methods with their
// sign kept along the path (the double cover stays visible), and per sample what explains the method: the
// lerped Euler triple and its gimbal margin, the raw lerped matrix and how far it is from a rotation,
// slerp's two weights, nlerp's unnormalised length. Angles in the request and the Euler triples in degrees.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "error/error.h"
#include "math/euler.h"
#include "math/interpolation.h"
#include "math/rotation_matrix.h"
#include "math/rotation_spec.h"

namespace qv {

enum class PathMethod { euler, matrix, nlerp, slerp, bezier };

struct PathRequest {
  PathMethod method = PathMethod::slerp;
  ParsedRotation from, to;                    // as parsed: Euler triples typed in `convention` are lerped as typed
  std::optional<EulerConvention> convention;  // euler only
  std::array<glm::dquat, 2> controls{};       // bezier only: the two middle control points (unit)
  SlerpArc arc = SlerpArc::shortest;          // slerp only
  int steps = 10;                             // 1 to 10000
};

struct PathSampleDetail {
  glm::dvec3 euler_deg{0.0};       // euler: the lerped triple
  double gimbal_margin_deg = 0.0;  // euler: its middle angle's margin to lock
  glm::dmat3 raw_matrix{1.0};      // matrix: (1 - t) R1 + t R2, before the projection
  RotationCheck raw_check;         // matrix
  SlerpWeights slerp_weights;      // slerp: sin((1 - t) theta) / sin theta, sin(t theta) / sin theta
  double lerp_length = 1.0;        // nlerp: |(1 - t) q1 + t q2| before normalising (q2 on q1's side)
};

struct InterpolationPath {
  glm::dquat from{1.0, 0.0, 0.0, 0.0}, to{1.0, 0.0, 0.0, 0.0};  // unit, the typed sign kept
  double angle_rad = 0.0;                                       // the rotation from FROM to TO, in [0, pi]
  double dot = 1.0;                                             // q1 . q2 as typed
  bool euler_typed = false;                           // euler: both ends typed in the convention, lerped as typed
  glm::dvec3 euler_from_deg{0.0}, euler_to_deg{0.0};  // euler: the triples lerped
  SlerpPlan arc;                                      // the slerp arc (for nlerp: the shortest, which nlerp follows)
  std::vector<OrientationSample> samples;             // steps + 1, t = 0, 1/steps, ..., 1
  std::vector<PathSampleDetail> details;              // one per sample
};

// The path, or a bad_input error: the literal slerp arc between q and -q (none is defined), typed Euler
// triples whose difference overflows a double (rpy:-1e308,0,0 -> rpy:1e308,0,0: no angle between them can be
// lerped), or a lerp that leaves the doubles on the way.
Expected<InterpolationPath> sample_interpolation(const PathRequest& request);

}  // namespace qv
