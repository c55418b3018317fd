// render_size.h: the largest picture quatview renders, for `--size WxH` and an event script's "size"
// lines alike. 16384 per side is what OSMesa and GL_MAX_RENDERBUFFER_SIZE allow here; 2^26 pixels
// (8192 x 8192, a 256 MiB RGBA frame) keeps one render's memory bounded: a 16384 x 16384 frame took
// 4.3 GB and 35 s.
#pragma once

#include <cstdint>

#include "error/error.h"

namespace qv {

inline constexpr int kMaxRenderSide = 16384;
inline constexpr std::uint64_t kMaxRenderPixels = std::uint64_t{1} << 26;

// Whether a width x height picture may be rendered (whole numbers, 1 to 16384 per side, at most 2^26
// pixels); otherwise a bad_input error whose sentence says the cap, e.g. "16384x16384 is over the
// render-size cap (at most 16384 per side and 67108864 pixels, 2^26)".
Expected<void> check_render_size(double width, double height);

}  // namespace qv
