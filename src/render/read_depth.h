// read_depth.h: the depth buffer's value under one pixel of the bound framebuffer, for picking the
// model's surface. Framebuffer pixels (not window units: the caller scales for HiDPI), origin top-left,
// y down, like the cursor; GL's bottom-up rows are flipped here.
#pragma once

#include <optional>

namespace qv {

// Window-space depth in [0, 1) under pixel (x, y) of a width x height framebuffer, or nothing when the
// pixel is outside it or shows the background (depth 1, the cleared value).
std::optional<float> read_depth_at(int x, int y, int width, int height);

}  // namespace qv
