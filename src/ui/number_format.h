// number_format.h: every number the panels and the status line show goes through format_number, so the
// same kind of value always reads the same way and fits its field. Bounded kinds (unit components,
// matrix entries, angles, radians) print a fixed number of digits after the point, so the columns of a
// matrix line up and a tiny entry reads as tiny (1.4e-8 in a rotation matrix is "0.00000001", never a
// clipped "1.4195002"); unbounded kinds print significant digits with an exponent when they need one.
// Values within 1e-12 of zero print as "0", and no value prints as "-0" (a negative value that rounds
// to zero loses its sign). widest_number() is the longest text a kind can give, for field widths.
#pragma once

#include <cstdint>
#include <string>

namespace qv {

enum class NumberKind {
  unit,           // |x| <= 1: quaternion and axis components: 6 decimals
  matrix_entry,   // |x| <= 1: 8 decimals (a typed-back matrix must pass the 1e-6 orthogonality check)
  matrix_cell,    // |x| < 1000: an entry of a matrix shown in a table (4x4 with translations): 3 decimals
  degrees,        // |x| <= 720: angles in degrees, 4 decimals
  degrees_short,  // |x| <= 720: angles in degrees on labels and sliders, 1 decimal
  radians,        // |x| <= 2 pi: rotation-vector components, 6 decimals
  world,          // model coordinates and lengths: 4 significant digits
  ratio,          // errors spanning many orders of magnitude (drift): 3 significant digits, always an exponent
  milliseconds,   // frame times: 1 decimal
  fraction,       // |x| <= 1e4: gains, radii, seconds, fractions of the way: 2 decimals
  parameter,      // [0, 1]: an interpolation's t: 3 decimals
  whole,          // |x| <= 1e6: speeds in degrees per second, counts: no decimals
};

struct FormattedNumber {
  char text[32] = {};
  const char* c_str() const { return text; }
  std::string str() const { return text; }
};

FormattedNumber format_number(double x, NumberKind kind);
// Appends format_number's text to `out` (the per-frame path reuses out's storage).
void append_number(std::string& out, double x, NumberKind kind);

// The longest text format_number gives for any value of the kind's range (digits as '8', the widest
// digit of proportional fonts; ImGui's default font is monospaced).
const char* widest_number(NumberKind kind);

// "(a, b, c, d)": `count` values of one kind in parentheses (a quaternion's w, x, y, z, a vector).
std::string format_tuple(const double* values, int count, NumberKind kind);

// A count with thousands separators: 199998 -> "199,998".
std::string grouped(std::uint64_t count);

}  // namespace qv
