// The window's input_wait_ms: the gaps between event polls while input is live, worked by hand on a
// made-up sequence of polls (times in seconds).
#include <gtest/gtest.h>

#include "hosts/input_wait.h"

namespace qv {
namespace {

InputEvent event(InputEvent::Type type) {
  InputEvent e;
  e.type = type;
  return e;
}

// One poll from `begins` to `returns` that brought `events`.
void poll(InputWaitClock* clock, double begins, double returns, std::initializer_list<InputEvent::Type> events = {}) {
  clock->poll_begins(begins);
  for (InputEvent::Type type : events) clock->event(event(type));
  clock->poll_returned(returns);
}

TEST(InputWaitClock, CountsTheBusyGapsWhileAButtonIsHeldOrThePointerMoves) {
  using T = InputEvent::Type;
  InputWaitClock clock;
  poll(&clock, 0.000, 0.000);              // the first poll: no gap before it
  poll(&clock, 0.010, 0.011, {T::press});  // 10 ms busy, the press arrived in it: counted
  poll(&clock, 0.030, 0.130);              // 19 ms busy with the button held; the 100 ms inside the wait are not a gap
  poll(&clock, 0.630, 0.631, {T::move});   // a 500 ms still frame in one piece: one long gap
  poll(&clock, 0.640, 0.641, {T::release});  // 9 ms, held when it began
  poll(&clock, 0.700, 0.900);                // 59 ms with nothing held and no pointer input: not counted
  poll(&clock, 1.000, 1.000, {T::key});      // a key is not pointer input: not counted
  const TimeHistogram& gaps = clock.gaps();
  EXPECT_EQ(gaps.count(), 4u);
  EXPECT_NEAR(gaps.max(), 500.0, 1e-6);
  // Nearest rank of {9, 10, 19, 500}: the 2nd, 10 ms, to a bin.
  EXPECT_NEAR(gaps.percentile(50), 10.0, TimeHistogram::kBinMs);
  EXPECT_EQ(gaps.report().count, 4u);
}

TEST(InputWaitClock, AReleaseWithoutItsPressHoldsNothing) {
  using T = InputEvent::Type;
  InputWaitClock clock;
  poll(&clock, 0.0, 0.0, {T::release});
  poll(&clock, 0.5, 0.5);  // no button is held: the 500 ms gap is not input waiting
  EXPECT_EQ(clock.gaps().count(), 0u);
  poll(&clock, 0.6, 0.6, {T::press});
  poll(&clock, 0.7, 0.7);
  EXPECT_EQ(clock.gaps().count(), 2u);  // the gap the press ended, and the one the held button began
}

}  // namespace
}  // namespace qv
