#pragma once
// Growth of stage 6 (+ the faces of stage 7) with the number of segments (issue 13): the
// full arrangement (every line across the image, O(n^2)) against the kinetic partition
// (segmenter/arrangement/kinetic.h), on random segments, one thread. `lineseg bench
// --growth` prints it; bench/partition_bench is the Google Benchmark of the same sets.

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "segmenter/arrangement/arrangement.h"

namespace lineseg {

// n segments in a width x height image, seeded: centres uniform in the image, directions
// uniform, lengths uniform in [10, 60] px (the short segments of a cluttered photograph; a
// York Urban photo at 640x480 has ~450 segments, median length ~25 px).
std::vector<LineSegment> RandomGrowthSegments(int n, int width, int height, uint32_t seed);

struct GrowthPoint {
  int segments = 0;
  double full_ms = 0.0, kinetic_ms = 0.0;  // median of the runs, BuildArrangement + faces
  int full_faces = 0, kinetic_faces = 0;
};

struct GrowthResult {
  int width = 0, height = 0, kinetic_hits = 0;
  std::vector<GrowthPoint> points;
  // Least-squares slopes of log(ms) against log(n): time ~ n^exponent.
  double full_exponent = 0.0, kinetic_exponent = 0.0;
};

// Times both partitions on RandomGrowthSegments(n, ...) for every n of `counts` (median of
// `runs`). The full arrangement is timed only up to `max_full_segments` (its cost is
// quadratic; the points beyond it have full_ms = 0 and are left out of its fit).
GrowthResult MeasurePartitionGrowth(const std::vector<int>& counts, int width, int height,
                                    int kinetic_hits, int runs, int max_full_segments);

// The least-squares slope of log(y) against log(x) over the pairs with x, y > 0.
double LogLogSlope(const std::vector<double>& x, const std::vector<double>& y);

std::string FormatGrowth(const GrowthResult& result);

}  // namespace lineseg
