#include "eval/speed/partition_growth.h"

#include <cmath>
#include <cstdio>
#include <random>

#include "core/timer.h"
#include "eval/metrics/timing.h"
#include "segmenter/polygons/polygons.h"

namespace lineseg {

std::vector<LineSegment> RandomGrowthSegments(int n, int width, int height, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0, width - 1), y(0, height - 1), len(10, 60),
      angle(0, 3.14159265358979323846);
  std::vector<LineSegment> segments;
  segments.reserve(n);
  for (int i = 0; i < n; ++i) {
    const Vec2 c(x(rng), y(rng));
    const double a = angle(rng), half = len(rng) / 2;
    const Vec2 d(std::cos(a) * half, std::sin(a) * half);
    segments.push_back({c - d, c + d});
  }
  return segments;
}

double LogLogSlope(const std::vector<double>& x, const std::vector<double>& y) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(x[i] > 0 && y[i] > 0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    n += 1;
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  const double den = n * sxx - sx * sx;
  return n >= 2 && den > 0 ? (n * sxy - sx * sy) / den : 0.0;
}

namespace {

// Median ms of `runs` builds (arrangement + faces) and the number of bounded faces.
double TimeBuild(const std::vector<LineSegment>& segments, int width, int height,
                 const ArrangementOptions& options, int runs, int* faces) {
  std::vector<double> ms;
  for (int r = 0; r < runs; ++r) {
    const auto t = SteadyClock::now();
    Arrangement a = BuildArrangement(segments, width, height, options);
    *faces = static_cast<int>(BuildFaces(&a).size());
    ms.push_back(MsSince(t));
  }
  return Median(ms);
}

}  // namespace

GrowthResult MeasurePartitionGrowth(const std::vector<int>& counts, int width, int height,
                                    int kinetic_hits, int runs, int max_full_segments) {
  GrowthResult result;
  result.width = width;
  result.height = height;
  result.kinetic_hits = kinetic_hits;
  ArrangementOptions full;
  full.full_max_segments = 0;  // never falls back: this measures the full arrangement
  ArrangementOptions kinetic;
  kinetic.partition = PartitionKind::kKinetic;
  kinetic.kinetic_hits = kinetic_hits;
  std::vector<double> n, full_ms, kinetic_ms;
  for (int count : counts) {
    const std::vector<LineSegment> s =
        RandomGrowthSegments(count, width, height, 1000u + static_cast<uint32_t>(count));
    GrowthPoint p;
    p.segments = count;
    if (count <= max_full_segments) {
      p.full_ms = TimeBuild(s, width, height, full, runs, &p.full_faces);
    }
    p.kinetic_ms = TimeBuild(s, width, height, kinetic, runs, &p.kinetic_faces);
    n.push_back(count);
    full_ms.push_back(p.full_ms);
    kinetic_ms.push_back(p.kinetic_ms);
    result.points.push_back(p);
  }
  result.full_exponent = LogLogSlope(n, full_ms);
  result.kinetic_exponent = LogLogSlope(n, kinetic_ms);
  return result;
}

std::string FormatGrowth(const GrowthResult& r) {
  std::string text;
  char line[256];
  std::snprintf(line, sizeof(line),
                "partition growth at %dx%d, random segments of 10-60 px, kinetic K = %d "
                "(stage 6 + faces, median ms)\n%10s %12s %12s %12s %14s\n",
                r.width, r.height, r.kinetic_hits, "segments", "full ms", "full faces",
                "kinetic ms", "kinetic faces");
  text += line;
  for (const GrowthPoint& p : r.points) {
    if (p.full_ms > 0) {
      std::snprintf(line, sizeof(line), "%10d %12.3f %12d %12.3f %14d\n", p.segments, p.full_ms,
                    p.full_faces, p.kinetic_ms, p.kinetic_faces);
    } else {
      std::snprintf(line, sizeof(line), "%10d %12s %12s %12.3f %14d\n", p.segments, "-", "-",
                    p.kinetic_ms, p.kinetic_faces);
    }
    text += line;
  }
  std::snprintf(line, sizeof(line),
                "fitted time ~ n^e (least squares on log-log): full e = %.2f, kinetic e = %.2f\n",
                r.full_exponent, r.kinetic_exponent);
  text += line;
  return text;
}

}  // namespace lineseg
