// scene_key.h: a fingerprint of everything the 3D view's draw calls depend on (matrices, orientations,
// lines, rings, ghosts, the mesh, the frame quality). A frame whose fingerprint equals the last drawn one
// shows the scene layer again instead of drawing the model again (render/scene_layer.h).
#pragma once

#include <cstdint>
#include <type_traits>
#include <vector>

namespace qv {

class SceneKey {
 public:
  // Only for types without padding (floats, glm vectors and matrices, integers): every byte is a value.
  template <typename T>
  SceneKey& add(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "hash values, not objects");
    return add_bytes(&value, sizeof value);
  }
  template <typename T>
  SceneKey& add_all(const std::vector<T>& values) {
    add(values.size());
    return values.empty() ? *this : add_bytes(values.data(), sizeof(T) * values.size());
  }
  SceneKey& add_bytes(const void* data, std::size_t bytes);
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

}  // namespace qv
