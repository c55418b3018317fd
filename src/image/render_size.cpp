#include "image/render_size.h"

#include <cmath>
#include <cstdio>

namespace qv {

Expected<void> check_render_size(double width, double height) {
  const std::string cap = "at most " + std::to_string(kMaxRenderSide) + " per side and " +
                          std::to_string(kMaxRenderPixels) + " pixels, 2^26";
  auto side_ok = [](double v) { return std::isfinite(v) && v == std::floor(v) && v >= 1 && v <= kMaxRenderSide; };
  char size[64];
  std::snprintf(size, sizeof size, "%.17gx%.17g", width, height);
  if (!side_ok(width) || !side_ok(height))
    return fail(ErrorKind::bad_input, std::string(size) + " is not a picture size (whole numbers, " + cap + ")");
  if (width * height > static_cast<double>(kMaxRenderPixels))
    return fail(ErrorKind::bad_input, std::string(size) + " is over the render-size cap (" + cap + ")");
  return {};
}

}  // namespace qv
