// load_options.h: what load_model() may do. The caps bound what a file can make us allocate; they are
// checked in 64-bit arithmetic against the totals a file declares, before anything is allocated, so a
// 58-byte file cannot ask for gigabytes. Zero-initialised fields mean "the default below".
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

namespace qv {

// How normals are made for primitives that have none (primitives with NORMAL keep theirs).
enum class NormalMode {
  smooth,  // area-weighted average of the faces around each shared vertex
  flat,    // one normal per face: vertices are unshared, so the mesh grows to 3 vertices per triangle
};

struct LoadOptions {
  // Totals over the drawn scene, after instancing (a mesh used by 3 nodes counts 3 times).
  std::uint64_t max_vertices = 64ull << 20;  // 67,108,864
  std::uint64_t max_indices = 192ull << 20;  // 64 Mi triangles
  // Bytes read from disk or decoded from data URIs: the model file, every buffer and every image.
  std::uint64_t max_bytes = 2ull << 30;  // 2 GiB
  // Pixels of one decoded texture (RGBA8, so 4 bytes each).
  std::uint64_t max_texture_pixels = 8192ull * 8192ull;
  // Pixels of all decoded textures of the model together (1 GiB of RGBA8: four 8192² textures). Each
  // image is decoded once however many textures use it; a texture that would pass this is dropped with
  // a warning naming it, checked from the image's header before any pixel is decoded.
  std::uint64_t max_model_texture_pixels = 1ull << 28;

  NormalMode missing_normals = NormalMode::smooth;
  bool load_textures = true;

  // Called from the loading thread with a fraction in [0, 1] that never decreases; may be empty.
  std::function<void(float fraction)> progress;
  // When set and it becomes true, the load stops at its next check and returns "loading cancelled".
  const std::atomic<bool>* cancel = nullptr;
};

}  // namespace qv
