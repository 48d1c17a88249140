#pragma once
// Summaries of repeated timings. Times are in milliseconds; the machine is shared and
// noisy, so the median (not the mean) is the figure to report, with the 10th and 90th
// percentiles as its spread.

#include <vector>

namespace lineseg {

// Percentile q in [0, 100] of the samples by linear interpolation between closest ranks:
// with the samples sorted as x_0 <= ... <= x_{n-1}, h = (n - 1) q / 100 and
//     P(q) = x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h))
// (Hyndman and Fan's definition 7, as in numpy's default). NaN for no samples.
double Percentile(std::vector<double> samples, double q);
double Median(std::vector<double> samples);
// Frames per second for a time per frame in ms; 0 for a non-positive time.
double FramesPerSecond(double ms_per_frame);

struct TimingSummary {
  int count = 0;
  double median_ms = 0.0;
  double p10_ms = 0.0;
  double p90_ms = 0.0;
  double min_ms = 0.0;
  double max_ms = 0.0;
  double fps = 0.0;  // FramesPerSecond(median_ms)
};

TimingSummary SummarizeTimings(const std::vector<double>& samples_ms);

}  // namespace lineseg
