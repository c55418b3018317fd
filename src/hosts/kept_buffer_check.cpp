#include "hosts/kept_buffer_check.h"

#include "render/read_pixels.h"

namespace qv {

bool KeptBufferCheck::before_frame(int age, glm::ivec2 framebuffer_size, bool exposed) {
  age_ = age;
  if (age == 1) return !exposed;
  if (age != 0 || failed_) return false;
  if (armed_ && probe_.x < framebuffer_size.x && probe_.y < framebuffer_size.y) {
    if (read_pixel_rgba(probe_.x, probe_.y) == expected_)
      ++matches_;
    else
      failed_ = true;
  }
  armed_ = false;
  return trusted() && !exposed;
}

void KeptBufferCheck::before_swap(glm::ivec2 framebuffer_size) {
  if (age_ != 0 || failed_ || framebuffer_size.x <= 0 || framebuffer_size.y <= 0) return;
  // The middle of the window: the model, whose pixels change from frame to frame.
  probe_ = framebuffer_size / 2;
  expected_ = read_pixel_rgba(probe_.x, probe_.y);
  armed_ = true;
}

}  // namespace qv
