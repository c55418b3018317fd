// pointer_path.h: one drag as the pointer made it (press, moves, release) in window units (origin top-left,
// y down), and the named paths of the trackball lab. Named paths are centred on the ball in a window of
// the given size; sizes are fractions of half the window's shorter side (the unit of the ball radius,
// TrackballSettings::radius_fraction), and events are about 1 px apart.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "error/error.h"

namespace qv {

struct PointerPath {
  std::string name;                  // "circle", or the script's file name
  glm::vec2 window{800.0f, 800.0f};  // window units
  std::vector<glm::vec2> points;     // press, moves..., release (at least two)
  bool closed() const;               // ends within half a pixel of where it started
};

enum class NamedPath {
  line,          // from the centre straight right by size
  circle,        // round the centre at distance size, once counter-clockwise, back to its start
  loop_back,     // from the centre right by size and back the same way
  rim_crossing,  // from the centre right to radius + size: across the silhouette at whole pixels
  spiral,        // from the centre out to distance size in two counter-clockwise turns
};

const char* name_of(NamedPath path);
std::optional<NamedPath> parse_named_path(std::string_view name);
const char* named_path_choices();  // "line, circle, loop-back, rim-crossing, spiral"

// A bad_input error when size or radius is not a finite number in (0, 10].
Expected<PointerPath> make_named_path(NamedPath path, float size, float radius, glm::vec2 window = {800.0f, 800.0f});

}  // namespace qv
