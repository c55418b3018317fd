#include "lab/lab_format.h"

#include <cstdio>

namespace qv {

std::string format_lab_value(const std::optional<double>& value, int decimals) {
  if (!value) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, *value);
  const std::string text = buf;
  // A tiny negative rounds to "-0.00": the sign of nothing.
  if (text[0] == '-' && text.find_first_not_of("0.", 1) == std::string::npos) return text.substr(1);
  return text;
}

}  // namespace qv
