#include "core/parallel_for_each.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace lineseg {
namespace {

TEST(ParallelForEachIndex, EveryIndexOnceWithOneStatePerWorker) {
  for (const int workers : {1, 3}) {
    std::mutex mutex;
    std::vector<int> seen(1000, 0);
    std::set<std::thread::id> threads;
    std::atomic<int> states{0};
    ParallelForEachIndex(
        seen.size(), workers, [&] { return ++states; },
        [&](int& state, size_t i) {
          std::lock_guard<std::mutex> lock(mutex);
          ++seen[i];
          threads.insert(std::this_thread::get_id());
          EXPECT_GE(state, 1);
        });
    for (size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i], 1) << i << ", " << workers;
    EXPECT_EQ(states.load(), workers);
    EXPECT_LE(threads.size(), static_cast<size_t>(workers));
    if (workers == 1) {
      EXPECT_EQ(*threads.begin(), std::this_thread::get_id());
    }
  }
  // More workers than indices: one an index; none at all for no index.
  std::atomic<int> states{0};
  ParallelForEachIndex(2, 8, [&] { return ++states; }, [](int&, size_t) {});
  EXPECT_EQ(states.load(), 2);
  ParallelForEachIndex(0, 8, [&] { return ++states; }, [](int&, size_t) {});
  EXPECT_EQ(states.load(), 2);
}

TEST(ParallelForEachIndex, TheFirstErrorStopsTheWorkersAndIsRethrown) {
  std::atomic<int> ran{0};
  try {
    ParallelForEachIndex(
        100000, 2, [] { return 0; },
        [&](int&, size_t i) {
          ++ran;
          if (i == 10) throw std::runtime_error("index 10");
        });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "index 10");
  }
  EXPECT_LT(ran.load(), 100000);
  // An error while a worker makes its state is rethrown too.
  EXPECT_THROW(ParallelForEachIndex(
                   5, 2, []() -> int { throw std::runtime_error("no context"); },
                   [](int&, size_t) {}),
               std::runtime_error);
}

}  // namespace
}  // namespace lineseg
