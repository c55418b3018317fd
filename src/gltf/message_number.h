// message_number.h: a count, index or byte offset as it appears in gltf/'s error and warning sentences
// ("accessor 7 ends 4096 bytes past bufferView 2"): plain decimal, no grouping.
#pragma once

#include <cstdint>
#include <string>

namespace qv {

inline std::string str(std::uint64_t value) { return std::to_string(value); }

}  // namespace qv
