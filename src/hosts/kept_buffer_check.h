// kept_buffer_check.h: whether the window's back buffer still holds the last frame, so a frame may repaint
// only what changed. A driver that knows says so through GLX_EXT_buffer_age (age 1); Mesa's software
// rasteriser under X keeps the buffer but reports age 0 ("unknown"). Then one pixel is read before each
// swap and again before the next frame: three matches in a row trust the buffer, and a single mismatch
// ends the trust for the rest of the session (every frame repaints everything, as without the check).
#pragma once

#include <cstdint>

#include <glm/vec2.hpp>

namespace qv {

class KeptBufferCheck {
 public:
  static constexpr int kMatchesToTrust = 3;
  // Before a frame is drawn (its framebuffer bound): whether the frame may repaint only what changed.
  // exposed: the window system asked for the whole picture again.
  bool before_frame(int age, glm::ivec2 framebuffer_size, bool exposed);
  // After the frame is drawn, before the swap.
  void before_swap(glm::ivec2 framebuffer_size);
  bool trusted() const { return !failed_ && matches_ >= kMatchesToTrust; }

 private:
  int age_ = 0;
  std::uint32_t expected_ = 0;
  glm::ivec2 probe_{-1};
  bool armed_ = false;
  int matches_ = 0;
  bool failed_ = false;
};

}  // namespace qv
