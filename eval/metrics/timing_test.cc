#include "eval/metrics/timing.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lineseg {
namespace {

TEST(Timing, PercentilesInterpolateBetweenRanks) {
  const std::vector<double> x{4.0, 1.0, 3.0, 2.0};  // sorted: 1 2 3 4
  EXPECT_DOUBLE_EQ(Median(x), 2.5);
  EXPECT_DOUBLE_EQ(Percentile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Percentile(x, 100.0), 4.0);
  EXPECT_DOUBLE_EQ(Percentile(x, 10.0), 1.3);  // h = 0.3
  EXPECT_DOUBLE_EQ(Median({5.0, 1.0, 9.0}), 5.0);
  EXPECT_TRUE(std::isnan(Median({})));
  EXPECT_THROW(Percentile(x, 101.0), std::invalid_argument);
}

TEST(Timing, SummaryAndFps) {
  const TimingSummary s = SummarizeTimings({10.0, 20.0, 5.0, 40.0, 8.0});
  EXPECT_EQ(s.count, 5);
  EXPECT_DOUBLE_EQ(s.median_ms, 10.0);
  EXPECT_DOUBLE_EQ(s.min_ms, 5.0);
  EXPECT_DOUBLE_EQ(s.max_ms, 40.0);
  EXPECT_DOUBLE_EQ(s.fps, 100.0);
  EXPECT_DOUBLE_EQ(FramesPerSecond(0.0), 0.0);
}

}  // namespace
}  // namespace lineseg
