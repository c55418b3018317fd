// typing_filter.h: which keys are mode keys. Keys act on what is under the pointer: a key that types a
// character (text_key: a letter, a digit, space, - = . /) reaches the 3D view only while the pointer is
// over it, never over a panel; every other key (with Ctrl or Alt, an F-key, Esc, Tab, Enter, the arrows)
// works everywhere. Over the view a text key is held for kMaxGapS: a run of kBurstKeys or more text keys,
// each less than kMaxGapS after the one before (so 4 come within 0.3 s, faster than a person presses mode
// keys), is typing that missed its field and is dropped whole. The decision uses only the events' own
// times, so a recorded script replays it exactly.
#pragma once

#include <string>
#include <vector>

#include "input/input_event.h"

namespace qv {

// A key that types a character when a text field has the keyboard.
bool is_text_key(const InputEvent& key);
// The panels keep this key from the view (only Ctrl+Q still quits): a text field has the keyboard, or it
// types a character and the pointer is over a panel. The window records no key the panels keep.
bool panels_keep_key(const InputEvent& key, bool pointer_over_panel, bool text_field_active);

class TypingFilter {
 public:
  static constexpr double kMaxGapS = 0.1;
  static constexpr int kBurstKeys = 4;

  // now: an auto-repeat of a key already taken as a mode key (it acts at once); held: wait for take_due;
  // dropped: part of a burst.
  enum class Outcome { now, held, dropped };
  // A text key over the view. Call take_due(key.time_s) first. A key equal to the one before it (an
  // auto-repeat) shares that key's fate and does not count towards a burst.
  Outcome add(const InputEvent& key);
  // The held keys due at t_s (no key followed within kMaxGapS): mode keys, oldest first. `due_s` is when
  // they fell due, the time they act at (the window's frame and a replay's next line agree on it).
  std::vector<InputEvent> take_due(double t_s, double& due_s);
  // Every held key at once, due or not (no input follows).
  std::vector<InputEvent> take_held();
  bool holding() const { return !held_.empty(); }
  // The keys dropped by the current (or last) burst.
  int dropped() const { return dropped_; }

 private:
  std::vector<InputEvent> held_;
  int counted_ = 0;        // distinct keys in held_ (auto-repeats not counted)
  bool in_burst_ = false;  // the keys since the last gap are being dropped
  bool passing_ = false;   // the held keys were taken as mode keys: an auto-repeat of the last passes
  int dropped_ = 0;
  double last_s_ = -1e9;  // the last text key's time
  double due_s_ = -1e9;   // when held_ falls due
  std::string last_key_;
};

}  // namespace qv
