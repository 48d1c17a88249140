#pragma once
// Test and benchmark helper (not part of the library): the York Urban line ground truth
// and a minimal length-based coverage metric, as the dataset's README defines it. The
// official metric lives in eval/; this one exists so segmenter tests need nothing above
// the segmenter layer.
//
// Coverage of segments A by segments B, within d_max pixels and a_max degrees: every
// segment of A is sampled at the centres of ceil(length) equal pieces, each piece
// weighing length / ceil(length); a sample is covered when some segment of B whose
// direction is within a_max of its segment's lies within d_max (point-to-segment
// distance) of it. coverage = covered length / total length of A.
//   recall    = coverage of the ground truth by the detections,
//   precision = coverage of the detections by the ground truth,
//   F         = 2 P R / (P + R).
// Lengths are summed over all images before dividing (micro average).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"

namespace lineseg::testing {

struct YorkImage {
  std::filesystem::path image_path;
  std::vector<LineSegment> truth;
};

// NAME.jpg + NAME.lines pairs of `dir`, sorted by name; empty when dir does not exist.
inline std::vector<YorkImage> ListYorkImages(const std::filesystem::path& dir) {
  std::vector<YorkImage> out;
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".jpg") continue;
    std::filesystem::path lines = entry.path();
    lines.replace_extension(".lines");
    std::ifstream in(lines);
    if (!in) throw Error("york: missing ground truth " + lines.string());
    YorkImage image{entry.path(), {}};
    double x0, y0, x1, y1;
    while (in >> x0 >> y0 >> x1 >> y1) image.truth.push_back({Vec2(x0, y0), Vec2(x1, y1)});
    out.push_back(std::move(image));
  }
  std::sort(out.begin(), out.end(),
            [](const YorkImage& a, const YorkImage& b) { return a.image_path < b.image_path; });
  return out;
}

struct CoverageSums {
  double covered = 0.0;
  double total = 0.0;
  double Ratio() const { return total > 0.0 ? covered / total : 0.0; }
};

// Adds the coverage of `a` by `b` (see above) to `sums`.
inline void AddCoverage(const std::vector<LineSegment>& a, const std::vector<LineSegment>& b,
                        double max_distance_px, double max_angle_deg, CoverageSums* sums) {
  const double max_angle_rad = max_angle_deg * std::numbers::pi / 180.0;
  std::vector<const LineSegment*> candidates;
  for (const LineSegment& s : a) {
    const double length = s.Length();
    if (length <= 0.0) continue;
    sums->total += length;
    candidates.clear();
    const double angle = s.AngleRad();
    for (const LineSegment& t : b) {
      if (AngleBetweenRad(angle, t.AngleRad()) <= max_angle_rad) candidates.push_back(&t);
    }
    const int pieces = static_cast<int>(std::ceil(length));
    for (int k = 0; k < pieces; ++k) {
      const Vec2 p = s.p0 + (s.p1 - s.p0) * ((k + 0.5) / pieces);
      for (const LineSegment* t : candidates) {
        if (DistancePointToSegment(p, *t) <= max_distance_px) {
          sums->covered += length / pieces;
          break;
        }
      }
    }
  }
}

}  // namespace lineseg::testing
