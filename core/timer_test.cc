#include "core/timer.h"

#include <gtest/gtest.h>

#include <thread>

namespace lineseg {
namespace {

// Sleeping guarantees at least the slept time; no upper bound is asserted (a shared
// machine may deschedule the test for any time).
TEST(Timer, MsSinceCountsAtLeastTheElapsedTime) {
  const SteadyClock::time_point start = SteadyClock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_GE(MsSince(start), 5.0);
}

TEST(Timer, LapRestartsAtEveryCall) {
  LapTimer timer;
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const double first = timer.Lap();
  const double second = timer.Lap();  // nothing in between: far below the 5 ms slept
  EXPECT_GE(first, 5.0);
  EXPECT_GE(second, 0.0);
  EXPECT_LT(second, first);
}

}  // namespace
}  // namespace lineseg
