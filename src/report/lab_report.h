// lab_report.h: the trackball lab's table (lab/trackball_lab.h) as aligned text or one JSON object.
// JSON keys: "path" {"name", "window": [w, h], "events", "closed"}, "radius_fraction", and "variants", one
// object each: "name", "surface", "angle", "mode", "closed_loop_deg", "rim_jump_deg", "homogeneity",
// "min_deg_per_px", "max_deg_per_px", "roll_deg", "follow_deg", "end_quat_wxyz". closed_loop_deg and
// roll_deg are null for a path that does not end where it started. Text rounds to 0.01 (homogeneity 0.001).
#pragma once

#include <ostream>

#include "json/json_writer.h"
#include "lab/trackball_lab.h"

namespace qv {

void write_lab_json(JsonWriter& json, const LabResult& result);
void write_lab_table(std::ostream& out, const LabResult& result);

}  // namespace qv
