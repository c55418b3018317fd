// osmesa_context.h: an offscreen OpenGL 3.3+ core context (Mesa OSMesa, llvmpipe) rendering into memory.
// libOSMesa is opened with dlopen when the first context is made, so the windowed viewer never loads it,
// and OSMesa (removed from Mesa 25.1) stays in this one file. GL is loaded through OSMesaGetProcAddress.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "error/error.h"

namespace qv {

class OsmesaContext {
 public:
  // A current context with an RGBA8 colour buffer and a 24-bit depth buffer of width x height pixels, and
  // the GL functions loaded; or an error (no_display: no libOSMesa, no 3.3 core; bad_input: 0x0 size, or
  // "out of memory": the address space the picture needs, about 16 bytes a pixel, asked for first, cannot
  // be had, or libOSMesa cannot be mapped).
  static Expected<std::unique_ptr<OsmesaContext>> create(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  Expected<void> resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  // The colour buffer, RGBA8, rows bottom to top (GL's order). Valid after render's finish_frame().
  const std::uint8_t* pixels() const { return buffer_.get(); }

 private:
  OsmesaContext() = default;
  void* context_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  // Not zero-filled: OSMesa writes every byte at the first flush, and a 4 MB memset is pure cost.
  std::unique_ptr<std::uint8_t[]> buffer_;
};

}  // namespace qv
