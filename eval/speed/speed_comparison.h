#pragma once
// Speed comparison of segmentation methods and line sources over the same frames (issue 4):
// every entry runs on every frame, `runs` times, interleaved (run r: frame 0 all entries,
// frame 1 all entries, ...), so that the load of a shared machine falls on all entries
// alike. Reported per entry: the median time with its interquartile range (25th-75th
// percentile, eval/metrics/timing.h), per-stage medians, and the mean count of what the
// entry produces (regions or lines). The caller sets the thread count (the CLI uses 1).

#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/json_io.h"

namespace lineseg {

struct BenchFrame {
  std::string name;
  cv::Mat bgr;  // CV_8UC3, at the benchmark's frame size
};

// What one run of an entry reports: its own wall-clock total (the entry times itself, from
// the decoded frame to its final output), the stages in the order they ran, and a count.
struct TimedRun {
  double total_ms = 0.0;
  std::vector<std::pair<std::string, double>> stages_ms;
  int count = 0;
};

struct BenchEntry {
  std::string group;  // "method" or "lines" (the two tables)
  std::string name;   // "paper", "issa", "lsd", ...
  std::function<TimedRun(const BenchFrame&)> run;
};

struct BenchRow {
  std::string group, name;
  int samples = 0;
  double median_ms = 0.0, p25_ms = 0.0, p75_ms = 0.0, min_ms = 0.0, max_ms = 0.0;
  // Over the frames, of each frame's median over the runs: the 90th percentile and the
  // largest, with that frame's name (a real photo's worst case, not one noisy sample).
  double frame_p90_ms = 0.0, frame_max_ms = 0.0;
  std::string worst_frame;
  std::vector<std::pair<std::string, double>> stage_median_ms;  // in first-run order
  double mean_count = 0.0;
};

struct SpeedComparison {
  int frames = 0;
  int runs = 0;
  int width = 0, height = 0;
  std::vector<BenchRow> rows;  // in entry order
};

// Runs every entry once on the first frame (warm-up, not recorded), then runs x frames
// times. Throws Error for runs < 1, no frames or no entries.
SpeedComparison CompareSpeed(const std::vector<BenchFrame>& frames,
                             const std::vector<BenchEntry>& entries, int runs);

// The two tables as text: per group, one line per entry with median, IQR, fps, the ratio
// to `reference` of that group (entry name; skipped when absent) and the stage medians.
std::string FormatSpeedTable(const SpeedComparison& comparison, const std::string& reference);

Json ToJson(const SpeedComparison& comparison);

// A speed ratio to report: how many times faster `faster` is than `slower`, both rows of
// `group`.
struct SpeedRatio {
  std::string group, faster, slower;
};
// "paper vs issa (method): 1.86x faster" per pair whose rows were both measured (median
// over median, from the same run); pairs with a missing row are left out.
std::string FormatSpeedRatios(const SpeedComparison& comparison,
                              const std::vector<SpeedRatio>& pairs);

}  // namespace lineseg
