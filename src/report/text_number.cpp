#include "report/text_number.h"

#include <cmath>
#include <cstdio>

namespace qv {

std::string format_text_number(double value) {
  if (!std::isfinite(value)) return "undefined";
  if (std::abs(value) < kTextZero) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", value);
  return buf;
}

}  // namespace qv
