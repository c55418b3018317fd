#include "lab/pointer_path.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace qv {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

struct PathName {
  NamedPath path;
  const char* name;
};
constexpr PathName kNames[] = {{NamedPath::line, "line"},
                               {NamedPath::circle, "circle"},
                               {NamedPath::loop_back, "loop-back"},
                               {NamedPath::rim_crossing, "rim-crossing"},
                               {NamedPath::spiral, "spiral"}};

bool usable(float v) { return std::isfinite(v) && v > 0.0f && v <= 10.0f; }

// Points from the centre along +x (y up) at whole-pixel distances 0..length_px.
void radial(std::vector<glm::vec2>& out, glm::vec2 centre, int length_px) {
  for (int d = 0; d <= length_px; ++d) out.push_back(centre + glm::vec2(float(d), 0.0f));
}

}  // namespace

bool PointerPath::closed() const { return points.size() >= 2 && glm::length(points.back() - points.front()) <= 3.0f; }

const char* name_of(NamedPath path) {
  for (const PathName& n : kNames)
    if (n.path == path) return n.name;
  return "line";
}

std::optional<NamedPath> parse_named_path(std::string_view name) {
  for (const PathName& n : kNames)
    if (name == n.name) return n.path;
  return std::nullopt;
}

const char* named_path_choices() { return "line, circle, loop-back, rim-crossing, spiral"; }

Expected<PointerPath> make_named_path(NamedPath path, float size, float radius, glm::vec2 window) {
  if (!usable(size)) return fail(ErrorKind::bad_input, "the path's size must be a number in (0, 10]");
  if (!usable(radius)) return fail(ErrorKind::bad_input, "the ball's radius must be a number in (0, 10]");
  PointerPath p;
  p.name = name_of(path);
  p.window = window;
  const glm::vec2 centre = glm::floor(window * 0.5f);  // whole pixels: rim-crossing meets the rim exactly
  const float unit_px = 0.5f * std::min(window.x, window.y);
  const float size_px = size * unit_px;
  const int size_whole = std::max(1, int(std::lround(size_px)));
  switch (path) {
    case NamedPath::line: radial(p.points, centre, size_whole); break;
    case NamedPath::loop_back:
      radial(p.points, centre, size_whole);
      for (int d = size_whole - 1; d >= 0; --d) p.points.push_back(centre + glm::vec2(float(d), 0.0f));
      break;
    case NamedPath::rim_crossing: radial(p.points, centre, int(std::lround(radius * unit_px)) + size_whole); break;
    case NamedPath::circle: {
      const int n = std::max(16, int(std::ceil(kTwoPi * size_px)));
      for (int k = 0; k <= n; ++k) {
        const double a = kTwoPi * k / n;
        p.points.push_back(centre + size_px * glm::vec2(float(std::cos(a)), -float(std::sin(a))));
      }
      p.points.back() = p.points.front();
      break;
    }
    case NamedPath::spiral: {
      const double turns = 2.0;
      const int n = std::max(32, int(std::ceil(kTwoPi * turns * size_px / 2.0)));
      for (int k = 0; k <= n; ++k) {
        const double s = double(k) / n;
        const double a = kTwoPi * turns * s;
        p.points.push_back(centre + float(s * size_px) * glm::vec2(float(std::cos(a)), -float(std::sin(a))));
      }
      break;
    }
  }
  return p;
}

}  // namespace qv
