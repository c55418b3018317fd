// printable.h: user input made safe to echo in a one-line message. Control characters (C0, DEL and the
// C1 range, so ESC sequences cannot recolour or rewrite the terminal) and bytes that are not UTF-8 become
// visible escapes (\n, \t, \x1b, \xff); text longer than the limit is cut at a character boundary and
// ends in "…", so a 120 KB argument cannot flood the error line.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace qv {

// The default cut: long enough for any real path or rotation spec, short enough for one terminal line.
inline constexpr std::size_t kPrintableMaxBytes = 160;
// Where a whole path is the output (`quatview render` prints the PNG it wrote): PATH_MAX (4096) bytes,
// each escaped to at most 4, so a path is never cut.
inline constexpr std::size_t kPrintablePathBytes = 4096 * 4;

// `text` escaped as above; the result (escapes included, "…" excluded) is at most max_bytes long.
std::string printable(std::string_view text, std::size_t max_bytes = kPrintableMaxBytes);

// printable(text) between single quotes: 'model.glb'.
std::string quoted_printable(std::string_view text, std::size_t max_bytes = kPrintableMaxBytes);

}  // namespace qv
