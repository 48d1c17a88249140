#pragma once
// Wall-clock stage timing. Every stage time in lineseg (Timing, timing_ms, lineseg bench)
// is measured with std::chrono::steady_clock, which never goes backwards.

#include <chrono>

namespace lineseg {

using SteadyClock = std::chrono::steady_clock;

// Milliseconds of wall clock from `start` to now.
inline double MsSince(SteadyClock::time_point start) {
  return std::chrono::duration<double, std::milli>(SteadyClock::now() - start).count();
}

// Times consecutive stages: `double ms = timer.Lap();` returns the milliseconds since the
// construction or the previous Lap().
class LapTimer {
 public:
  LapTimer() : start_(SteadyClock::now()) {}
  double Lap() {
    const SteadyClock::time_point now = SteadyClock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - start_).count();
    start_ = now;
    return ms;
  }

 private:
  SteadyClock::time_point start_;
};

}  // namespace lineseg
