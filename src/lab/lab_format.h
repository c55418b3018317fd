// lab_format.h: how the trackball lab's numbers are written in a table (the command's text and the Lab
// section alike): fixed decimals, "-" for a measure the path has none of, never "-0.00".
#pragma once

#include <optional>
#include <string>

namespace qv {

std::string format_lab_value(const std::optional<double>& value, int decimals);

}  // namespace qv
