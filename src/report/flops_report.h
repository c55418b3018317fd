// flops_report.h: `quatview rotation flops`, the lecture's comparison table (G. Zachmann, "Rotationen",
// Computer-Graphik I, University of Bremen) as the program measures it: the multiply and add counts of
// math/flop_count.h beside the lecture's figures, and the floats each representation stores
// (math/representation_storage.h). JSON members for the object the caller opened, or two text tables.
#pragma once

#include <ostream>
#include <vector>

#include "json/json_writer.h"
#include "math/flop_count.h"
#include "math/representation_storage.h"

namespace qv {

// Keys: one per operation {mul, add, total, lecture, code}, note, axis_angle_note, storage {one per
// representation {floats, lecture, stored_as}, note}.
void write_flops(JsonWriter& json, const std::vector<OperationFlops>& counts,
                 const std::vector<RepresentationStorage>& storage);
void print_flops(std::ostream& out, const std::vector<OperationFlops>& counts,
                 const std::vector<RepresentationStorage>& storage);

}  // namespace qv
