// interpolation_report.h: an interpolation path (math/interpolation_path.h) as `quatview rotation
// interpolate` prints it: JSON members for the object the caller opened, or a text table with one line per
// sample. The samples' quaternions keep the sign the path gives them (q and -q are the same rotation, and a
// slerp that takes the short way past a negative q1 . q2 ends at -TO); slerp says which arc it took; with
// `explain`, q1 . q2, theta = acos of it (half the rotation angle) and per sample slerp's weights or nlerp's
// unnormalised length. Angles in degrees; angular speeds in degrees per unit t.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "json/json_writer.h"
#include "math/interpolation_path.h"

namespace qv {

struct InterpolationLabels {
  std::string from, to, method;       // as typed
  std::vector<std::string> controls;  // bezier's, as typed
  bool explain = false;
};

void write_interpolation(JsonWriter& json, const PathRequest& request, const InterpolationPath& path,
                         const InterpolationLabels& labels);
void print_interpolation(std::ostream& out, const PathRequest& request, const InterpolationPath& path,
                         const InterpolationLabels& labels);

}  // namespace qv
