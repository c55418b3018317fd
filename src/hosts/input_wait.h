// input_wait.h: how long input could wait unhandled in the window, for STATE.json's
// "frames"."input_wait_ms". GLFW gives no arrival time, so the measure is the loop's: the gaps between
// one event poll returning and the next one starting — the time the loop was busy (panels, a frame, a
// swap) and could not take an event. Waiting inside a poll is not a gap: input that arrives then is
// handled at once. A gap counts while input is live: a mouse button was held when it began, or the
// poll that ends it brings pointer input (a press, move, release or scroll that arrived during it). A
// still frame drawn in one piece shows up as one long gap.
#pragma once

#include "hosts/frame_stats.h"
#include "input/input_event.h"

namespace qv {

class InputWaitClock {
 public:
  // The loop is about to poll (or wait for) events at `now_s`: the gap since the last poll returned ends.
  void poll_begins(double now_s);
  // One event the poll returned.
  void event(const InputEvent& e);
  // The poll returned at `now_s` with all its events passed to event(): the gap ending at its start is
  // recorded if input was live, and a new gap begins.
  void poll_returned(double now_s);
  const TimeHistogram& gaps() const { return gaps_; }

 private:
  TimeHistogram gaps_;
  double returned_s_ = -1.0;  // the last poll's return; < 0 before the first
  double gap_ms_ = -1.0;      // the gap that ended at the last poll_begins; < 0 when none
  bool held_at_gap_start_ = false;
  bool pointer_this_poll_ = false;
  int buttons_held_ = 0;
};

}  // namespace qv
