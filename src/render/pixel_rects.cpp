#include "render/pixel_rects.h"

#include <algorithm>

namespace qv {
namespace {

bool overlap(const PixelRect& a, const PixelRect& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

PixelRect join(const PixelRect& a, const PixelRect& b) {
  const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
  const int x1 = std::max(a.x + a.w, b.x + b.w), y1 = std::max(a.y + a.h, b.y + b.h);
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace

bool empty(const PixelRect& r) { return r.w <= 0 || r.h <= 0; }

bool operator==(const PixelRect& a, const PixelRect& b) { return a.x == b.x && a.y == b.y && a.w == b.w && a.h == b.h; }

PixelRect intersection(const PixelRect& a, const PixelRect& b) {
  const int x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const int x1 = std::min(a.x + a.w, b.x + b.w), y1 = std::min(a.y + a.h, b.y + b.h);
  return x1 > x0 && y1 > y0 ? PixelRect{x0, y0, x1 - x0, y1 - y0} : PixelRect{};
}

void merge_rects(std::vector<PixelRect>& rects, std::size_t limit) {
  // Each rectangle is added as the pieces of it no earlier one covers (up to four per overlap), so the
  // union stays exactly the same and nothing is repainted twice.
  // Kept from call to call (each thread its own): a steady frame allocates nothing.
  static thread_local std::vector<PixelRect> out, pieces, next;
  out.clear();
  for (const PixelRect& r : rects) {
    if (empty(r)) continue;
    pieces.assign(1, r);
    for (const PixelRect& e : out) {
      next.clear();
      for (const PixelRect& p : pieces) {
        if (!overlap(p, e)) {
          next.push_back(p);
          continue;
        }
        const int px1 = p.x + p.w, py1 = p.y + p.h, ex1 = e.x + e.w, ey1 = e.y + e.h;
        if (p.y < e.y) next.push_back({p.x, p.y, p.w, e.y - p.y});  // below e
        if (py1 > ey1) next.push_back({p.x, ey1, p.w, py1 - ey1});  // above e
        const int y0 = std::max(p.y, e.y), y1 = std::min(py1, ey1);
        if (p.x < e.x) next.push_back({p.x, y0, e.x - p.x, y1 - y0});  // left of e
        if (px1 > ex1) next.push_back({ex1, y0, px1 - ex1, y1 - y0});  // right of e
      }
      pieces.swap(next);
    }
    out.insert(out.end(), pieces.begin(), pieces.end());
  }
  if (out.size() > limit) {
    PixelRect all = out.front();
    for (const PixelRect& r : out) all = join(all, r);
    out.assign(1, all);
  }
  rects.assign(out.begin(), out.end());
}

}  // namespace qv
