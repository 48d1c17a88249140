#pragma once
// Index-parallel work with one state per worker thread: what `lineseg render --jobs` (one
// GL context a worker) and `lineseg eval --jobs` (one frame preparer a worker) share.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace lineseg {

// Calls body(state, i) once for every i in [0, count), on `workers` threads (clamped to
// [1, count]; with one, on the caller's thread; none for count 0). Each thread first makes its own state with
// make_state() (returned by value; it may be neither copyable nor movable) and takes the
// next index until none is left, so the indices run in order of start but finish in any
// order: body locks whatever it shares. The first exception, from make_state or body, stops
// every worker before its next index and is rethrown here once all have stopped.
template <typename MakeState, typename Body>
void ParallelForEachIndex(size_t count, int workers, MakeState make_state, Body body) {
  if (count == 0) return;  // no state is made
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&] {
    try {
      auto state = make_state();
      while (!stop) {
        const size_t i = next++;
        if (i >= count) break;
        body(state, i);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
  };
  const size_t n = std::min<size_t>(std::max(workers, 1), count);  // count > 0 here
  if (n == 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (size_t k = 0; k < n; ++k) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace lineseg
