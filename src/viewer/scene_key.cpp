#include "viewer/scene_key.h"

#include <functional>
#include <string_view>
#include <type_traits>
#include <vector>

#include "viewer/aggregate_fields.h"

namespace qv {
namespace {

template <typename T>
struct IsVector : std::false_type {};
template <typename T, typename A>
struct IsVector<std::vector<T, A>> : std::true_type {};

class Hasher {
 public:
  // Plain structs member by member (their padding is no value), lists element by element, everything
  // else (numbers, enums, glm's vectors, quaternions and matrices: floats without padding) byte by byte.
  template <typename T>
  void add(const T& value) {
    if constexpr (IsVector<T>::value) {
      add(value.size());
      for (const auto& element : value) add(element);
    } else if constexpr (std::is_aggregate_v<T>) {
      for_each_field(value, [&](const auto& member) { add(member); });
    } else {
      static_assert(std::is_trivially_copyable_v<T> && sizeof(T) % alignof(T) == 0, "hash values, not objects");
      add_bytes(&value, sizeof value);
    }
  }
  std::uint64_t value() const { return hash_; }

 private:
  void add_bytes(const void* data, std::size_t bytes) {
    const std::uint64_t h = std::hash<std::string_view>{}(std::string_view(static_cast<const char*>(data), bytes));
    hash_ ^= h + 0x9e3779b97f4a7c15ull + (hash_ << 6) + (hash_ >> 2);
  }
  std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

}  // namespace

std::uint64_t scene_key(const SceneDrawParams& params) {
  Hasher hasher;
  hasher.add(params);
  return hasher.value();
}

}  // namespace qv
