// pixel_rects.h: sets of framebuffer rectangles for the frames that repaint only what changed. A set is
// kept disjoint: laying a translucent layer over a rectangle twice would blend it twice.
#pragma once

#include <vector>

#include "render/draw_region.h"

namespace qv {

bool empty(const PixelRect& r);
bool operator==(const PixelRect& a, const PixelRect& b);
inline bool operator!=(const PixelRect& a, const PixelRect& b) { return !(a == b); }
// The common part (empty when they do not overlap).
PixelRect intersection(const PixelRect& a, const PixelRect& b);
// Makes the set disjoint with the same union: each rectangle keeps only the parts no earlier one covers
// (empty ones go). More than `limit` pieces become their one bounding box.
void merge_rects(std::vector<PixelRect>& rects, std::size_t limit = 32);

}  // namespace qv
