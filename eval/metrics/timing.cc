#include "eval/metrics/timing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lineseg {

double Percentile(std::vector<double> samples, double q) {
  if (!(q >= 0.0 && q <= 100.0)) throw std::invalid_argument("Percentile: q not in [0, 100]");
  if (samples.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(samples.begin(), samples.end());
  const double h = (samples.size() - 1) * q / 100.0;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, samples.size() - 1);
  return samples[lo] + (h - lo) * (samples[hi] - samples[lo]);
}

double Median(std::vector<double> samples) { return Percentile(std::move(samples), 50.0); }

double FramesPerSecond(double ms_per_frame) {
  return ms_per_frame > 0.0 ? 1000.0 / ms_per_frame : 0.0;
}

TimingSummary SummarizeTimings(const std::vector<double>& samples_ms) {
  TimingSummary s;
  s.count = static_cast<int>(samples_ms.size());
  if (samples_ms.empty()) return s;
  s.median_ms = Median(samples_ms);
  s.p10_ms = Percentile(samples_ms, 10.0);
  s.p90_ms = Percentile(samples_ms, 90.0);
  const auto [lo, hi] = std::minmax_element(samples_ms.begin(), samples_ms.end());
  s.min_ms = *lo;
  s.max_ms = *hi;
  s.fps = FramesPerSecond(s.median_ms);
  return s;
}

}  // namespace lineseg
