#include "viewer/scene_key.h"

#include <functional>
#include <string_view>

namespace qv {

SceneKey& SceneKey::add_bytes(const void* data, std::size_t bytes) {
  const std::uint64_t h = std::hash<std::string_view>{}(std::string_view(static_cast<const char*>(data), bytes));
  hash_ ^= h + 0x9e3779b97f4a7c15ull + (hash_ << 6) + (hash_ >> 2);
  return *this;
}

}  // namespace qv
