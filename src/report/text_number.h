// text_number.h: how every text printer of `quatview rotation` writes a number. Text is for reading, so it
// shows what the data supports: 12 significant digits (a double carries about 16, and the last ones are
// rounding noise: 119.99999999999999 degrees reads 120), anything below 1e-12 in magnitude as 0 (2.2e-16
// is a rounded zero, not a value), and never -0. --json keeps full precision (%.17g, json_writer.h), so a
// number that must parse back bit for bit is taken from the JSON.
#pragma once

#include <string>

namespace qv {

// Below this magnitude a printed number is 0.
inline constexpr double kTextZero = 1e-12;

// value with %.12g, 0 for |value| < kTextZero, no -0. Non-finite values never reach a printer (callers refuse
// them first); they print as "undefined" rather than "nan".
std::string format_text_number(double value);

}  // namespace qv
