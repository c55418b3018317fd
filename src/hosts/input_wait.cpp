#include "hosts/input_wait.h"

namespace qv {

void InputWaitClock::poll_begins(double now_s) {
  gap_ms_ = returned_s_ >= 0.0 ? (now_s - returned_s_) * 1000.0 : -1.0;
  pointer_this_poll_ = false;
}

void InputWaitClock::event(const InputEvent& e) {
  using T = InputEvent::Type;
  if (e.type == T::press) ++buttons_held_;
  // A release without its press (the button went down over another window) cannot make the count negative.
  if (e.type == T::release && buttons_held_ > 0) --buttons_held_;
  if (e.type == T::press || e.type == T::move || e.type == T::release || e.type == T::scroll) pointer_this_poll_ = true;
}

void InputWaitClock::poll_returned(double now_s) {
  if (gap_ms_ >= 0.0 && (held_at_gap_start_ || pointer_this_poll_)) gaps_.add(gap_ms_);
  gap_ms_ = -1.0;
  returned_s_ = now_s;
  held_at_gap_start_ = buttons_held_ > 0;
}

}  // namespace qv
