#include "ui/number_format.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace qv {
namespace {

struct Style {
  bool fixed;  // digits after the point (else significant digits)
  int digits;
  double max_abs;         // fixed: beyond it, significant digits with an exponent
  int beyond_digits = 6;  // fixed: the significant digits beyond max_abs
};

Style style_of(NumberKind kind) {
  switch (kind) {
    case NumberKind::unit: return {true, 6, 1.0 + 1e-9};
    case NumberKind::matrix_entry: return {true, 8, 1.0 + 1e-9};
    case NumberKind::matrix_cell: return {true, 3, 999.9994, 3};
    case NumberKind::degrees: return {true, 4, 720.0};
    case NumberKind::degrees_short: return {true, 1, 720.0};
    case NumberKind::radians: return {true, 6, 6.3};
    case NumberKind::world: return {false, 4, 0.0};
    case NumberKind::ratio: return {false, 3, 0.0};
    case NumberKind::milliseconds: return {true, 1, 99999.0};
    case NumberKind::fraction: return {true, 2, 1e4};
    case NumberKind::parameter: return {true, 3, 1.0 + 1e-9};
    case NumberKind::whole: return {true, 0, 1e6};
  }
  return {false, 6, 0.0};
}

// "-0.000" and "-0" lose their sign: a negative value that rounds to zero shows as zero.
void drop_negative_zero(char* text) {
  if (text[0] != '-') return;
  for (const char* p = text + 1; *p && *p != 'e'; ++p)
    if (*p >= '1' && *p <= '9') return;
  std::memmove(text, text + 1, std::strlen(text));
}

}  // namespace

FormattedNumber format_number(double x, NumberKind kind) {
  FormattedNumber out;
  if (std::isnan(x)) {
    std::snprintf(out.text, sizeof out.text, "nan");
    return out;
  }
  if (std::isinf(x)) {
    std::snprintf(out.text, sizeof out.text, x > 0 ? "inf" : "-inf");
    return out;
  }
  if (std::abs(x) < 1e-12) {
    out.text[0] = '0';
    return out;
  }
  const Style s = style_of(kind);
  if (kind == NumberKind::ratio) {
    // Tiny enough for a three-digit exponent is zero for every error shown here.
    if (std::abs(x) < 1e-99) {
      out.text[0] = '0';
      return out;
    }
    std::snprintf(out.text, sizeof out.text, "%.*e", s.digits - 1, x);
  } else if (s.fixed && std::abs(x) <= s.max_abs) {
    std::snprintf(out.text, sizeof out.text, "%.*f", s.digits, x);
  } else {
    std::snprintf(out.text, sizeof out.text, "%.*g", s.fixed ? s.beyond_digits : s.digits, x);
  }
  drop_negative_zero(out.text);
  return out;
}

void append_number(std::string& out, double x, NumberKind kind) { out += format_number(x, kind).c_str(); }

const char* widest_number(NumberKind kind) {
  switch (kind) {
    case NumberKind::unit: return "-0.888888";
    case NumberKind::matrix_entry: return "-0.88888888";
    case NumberKind::matrix_cell: return "-8.88e+88";  // the exponent form: a float's at most 3.4e38
    case NumberKind::degrees: return "-888.8888";
    case NumberKind::degrees_short: return "-888.8";
    case NumberKind::radians: return "-8.888888";
    case NumberKind::world: return "-8.888e-88";
    case NumberKind::ratio: return "-8.88e-88";
    case NumberKind::milliseconds: return "88888.8";
    case NumberKind::fraction: return "-8888.88";
    case NumberKind::parameter: return "-8.888";
    case NumberKind::whole: return "-888888";
  }
  return "";
}

std::string format_tuple(const double* values, int count, NumberKind kind) {
  std::string out = "(";
  for (int i = 0; i < count; ++i) {
    if (i) out += ", ";
    append_number(out, values[i], kind);
  }
  return out + ")";
}

std::string grouped(std::uint64_t count) {
  std::string digits = std::to_string(count), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

}  // namespace qv
