#include "eval/speed/speed_comparison.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace lineseg {
namespace {

// Fake entries report given times, so the statistics are checked exactly (no clock).
TEST(SpeedComparison, RunsEveryEntryOnEveryFrameAndSummarizes) {
  std::vector<BenchFrame> frames(3);
  for (int i = 0; i < 3; ++i) {
    frames[i].name = "f" + std::to_string(i);
    frames[i].bgr = cv::Mat(4, 6, CV_8UC3, cv::Scalar(i));
  }
  std::vector<std::string> calls;
  double next_a = 0.0;
  const BenchEntry a{"method", "a", [&](const BenchFrame& f) {
                       calls.push_back("a" + f.name);
                       next_a += 1.0;  // 1, 2, ... (the warm-up gets 1)
                       return TimedRun{next_a, {{"x", 2 * next_a}, {"y", 0.5}}, 10};
                     }};
  const BenchEntry b{"lines", "b", [&](const BenchFrame& f) {
                       calls.push_back("b" + f.name);
                       return TimedRun{4.0, {}, static_cast<int>(f.bgr.at<cv::Vec3b>(0, 0)[0])};
                     }};
  const SpeedComparison c = CompareSpeed(frames, {a, b}, /*runs=*/2);
  // Warm-up on frame 0, then interleaved: per run, per frame, every entry.
  const std::vector<std::string> expected = {"af0", "bf0", "af0", "bf0", "af1", "bf1",
                                             "af2", "bf2", "af0", "bf0", "af1", "bf1",
                                             "af2", "bf2"};
  EXPECT_EQ(calls, expected);
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_EQ(c.frames, 3);
  EXPECT_EQ(c.width, 6);
  // a's recorded totals are 2..7: median 4.5, p25 3.25, p75 5.75 (linear interpolation).
  EXPECT_EQ(c.rows[0].samples, 6);
  EXPECT_DOUBLE_EQ(c.rows[0].median_ms, 4.5);
  EXPECT_DOUBLE_EQ(c.rows[0].p25_ms, 3.25);
  EXPECT_DOUBLE_EQ(c.rows[0].p75_ms, 5.75);
  EXPECT_DOUBLE_EQ(c.rows[0].min_ms, 2.0);
  ASSERT_EQ(c.rows[0].stage_median_ms.size(), 2u);
  EXPECT_EQ(c.rows[0].stage_median_ms[0].first, "x");
  EXPECT_DOUBLE_EQ(c.rows[0].stage_median_ms[0].second, 9.0);
  EXPECT_DOUBLE_EQ(c.rows[0].mean_count, 10.0);
  EXPECT_DOUBLE_EQ(c.rows[1].mean_count, 1.0);  // frames give counts 0, 1, 2
  const std::string table = FormatSpeedTable(c, "a");
  EXPECT_NE(table.find("method"), std::string::npos);
  EXPECT_NE(table.find("lines"), std::string::npos);
  EXPECT_EQ(ToJson(c)["rows"][1]["median_ms"], 4.0);
}

TEST(SpeedComparison, RefusesEmptyInput) {
  const BenchEntry a{"method", "a", [](const BenchFrame&) { return TimedRun{}; }};
  EXPECT_THROW(CompareSpeed({}, {a}, 1), Error);
  EXPECT_THROW(CompareSpeed({BenchFrame{"f", cv::Mat(2, 2, CV_8UC3)}}, {}, 1), Error);
  EXPECT_THROW(CompareSpeed({BenchFrame{"f", cv::Mat(2, 2, CV_8UC3)}}, {a}, 0), Error);
}

}  // namespace
}  // namespace lineseg
