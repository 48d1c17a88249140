#include "segmenter/arrangement/kinetic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "segmenter/arrangement/arrangement.h"
#include "segmenter/arrangement/validate.h"
#include "segmenter/polygons/polygons.h"

namespace lineseg {
namespace {

// All cases live in a 100 x 80 image: the rectangle [-0.5, 99.5] x [-0.5, 79.5].
constexpr int kWidth = 100;
constexpr int kHeight = 80;

LineSegment Seg(double x0, double y0, double x1, double y1) {
  return {Vec2(x0, y0), Vec2(x1, y1)};
}

ArrangementOptions Kinetic(int hits) {
  ArrangementOptions o;
  o.partition = PartitionKind::kKinetic;
  o.kinetic_hits = hits;
  return o;
}

// Builds, faces, validates (every check, planarity included) and returns the bounded
// faces' areas, sorted.
std::vector<double> FaceAreas(const std::vector<LineSegment>& segments,
                              const ArrangementOptions& options, Arrangement* out = nullptr) {
  Arrangement a = BuildArrangement(segments, kWidth, kHeight, options);
  const std::vector<ConvexPolygon> faces = BuildFaces(&a);
  ValidateOptions v;
  v.check_planarity = true;
  std::string error;
  EXPECT_TRUE(Validate(a, &error, v)) << error;
  std::vector<double> areas;
  for (const ConvexPolygon& f : faces) areas.push_back(f.area);
  std::sort(areas.begin(), areas.end());
  if (out != nullptr) *out = std::move(a);
  return areas;
}

void ExpectAreas(const std::vector<double>& got, std::vector<double> want) {
  std::sort(want.begin(), want.end());
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-9) << i;
}

TEST(Kinetic, TwoCrossingSegmentsGiveTheFourQuadrants) {
  // Both detected segments cross the whole image: the same 4 quadrants for every K.
  for (int k : {1, 2, 3}) {
    SCOPED_TRACE(k);
    ExpectAreas(FaceAreas({Seg(-0.5, 39.5, 99.5, 39.5), Seg(49.5, -0.5, 49.5, 79.5)}, Kinetic(k)),
                {2000, 2000, 2000, 2000});
  }
}

TEST(Kinetic, ShortCrossingSegmentsGrowToTheBorder) {
  // Two short segments crossing at (49.5, 39.5): the crossing of detected extents is no hit,
  // so with K = 1 every end grows to the border: the 4 quadrants again.
  ExpectAreas(FaceAreas({Seg(40, 39.5, 60, 39.5), Seg(49.5, 30, 49.5, 50)}, Kinetic(1)),
              {2000, 2000, 2000, 2000});
}

TEST(Kinetic, ASegmentStopsOnAnotherAsATJunction) {
  // A full-width horizontal line at y = 39.5 and a vertical segment above it: with K = 1 its
  // lower end stops on the horizontal line (a T-junction), its upper end at the top border:
  // the top half is split in two (50 x 40 each), the bottom half (100 x 40) is whole.
  const std::vector<LineSegment> s = {Seg(-0.5, 39.5, 99.5, 39.5), Seg(49.5, 10, 49.5, 30)};
  Arrangement a;
  ExpectAreas(FaceAreas(s, Kinetic(1), &a), {2000, 2000, 4000});
  // V: 4 corners, 2 ends of the horizontal line, the top end and the T-junction.
  EXPECT_EQ(a.NumVertices(), 8);
  EXPECT_EQ(a.NumEdges(), 10);
  // With K = 2 the lower end crosses (first hit) and stops at the bottom border.
  ExpectAreas(FaceAreas(s, Kinetic(2)), {2000, 2000, 2000, 2000});
}

TEST(Kinetic, ASquareOfFourSegmentsWithOneHitIsClosed) {
  // The sides of the square [30, 70] x [20, 60], each short of the corners: the horizontal
  // ones by 5 px, the vertical ones by 3 px. The vertical ends reach the corners first
  // (time 3) and pass; the horizontal ends arrive at time 5 on the vertical lines' grown
  // extents and stop (K = 1). The vertical lines go on to the borders. Faces: the square,
  // the strips left and right of it (full height) and the pieces above and below it.
  const std::vector<LineSegment> s = {Seg(35, 20, 65, 20), Seg(70, 23, 70, 57),
                                      Seg(65, 60, 35, 60), Seg(30, 57, 30, 23)};
  const std::vector<double> areas = FaceAreas(s, Kinetic(1));
  ExpectAreas(areas, {40 * 40, 30.5 * 80, 29.5 * 80, 40 * 20.5, 40 * 19.5});
  double sum = 0;
  for (double x : areas) sum += x;
  EXPECT_NEAR(sum, kWidth * kHeight, 1e-9);
  // The full arrangement of the same four lines has 9 faces.
  EXPECT_EQ(FaceAreas(s, ArrangementOptions{}).size(), 9u);
}

TEST(Kinetic, SimultaneousArrivalIsOneHit) {
  // All sides 5 px short: every corner is reached by two tips at once (time 5). One of them
  // hits and stops, the other passes: the square is still closed, every face convex.
  const std::vector<LineSegment> s = {Seg(35, 20, 65, 20), Seg(70, 25, 70, 55),
                                      Seg(65, 60, 35, 60), Seg(30, 55, 30, 25)};
  const std::vector<double> areas = FaceAreas(s, Kinetic(1));
  EXPECT_NE(std::find_if(areas.begin(), areas.end(),
                         [](double x) { return std::abs(x - 1600) < 1e-9; }),
            areas.end());
  EXPECT_EQ(areas.size(), 5u);
}

// Random segments of length 5..40 px anywhere in the image.
std::vector<LineSegment> RandomSegments(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0, kWidth - 1), y(0, kHeight - 1), len(5, 40),
      angle(0, 3.14159265358979);
  std::vector<LineSegment> s;
  for (int i = 0; i < n; ++i) {
    const Vec2 c(x(rng), y(rng));
    const double a = angle(rng), l = len(rng) / 2;
    const Vec2 d(std::cos(a) * l, std::sin(a) * l);
    s.push_back({c - d, c + d});
  }
  return s;
}

TEST(Kinetic, LargeKIsTheFullArrangement) {
  // Every end grows to the border: the same vertices, edges and faces as the paper's.
  ArrangementOptions full;
  full.full_max_segments = 0;
  for (uint32_t seed = 1; seed <= 200; ++seed) {
    SCOPED_TRACE(seed);
    const std::vector<LineSegment> s = RandomSegments(5 + seed % 20, seed);
    Arrangement a, b;
    const std::vector<double> fa = FaceAreas(s, full, &a);
    const std::vector<double> fb = FaceAreas(s, Kinetic(kMaxKineticHits), &b);
    EXPECT_EQ(a.NumVertices(), b.NumVertices());
    EXPECT_EQ(a.NumEdges(), b.NumEdges());
    ExpectAreas(fb, fa);
  }
}

TEST(Kinetic, RandomSegmentsGiveValidPartitionsBoundedByTheHits) {
  for (int k : {1, 2, 3}) {
    for (uint32_t seed = 1; seed <= 100; ++seed) {
      SCOPED_TRACE("K " + std::to_string(k) + " seed " + std::to_string(seed));
      const int n = 5 + static_cast<int>(seed % 30);
      const std::vector<LineSegment> s = RandomSegments(n, 1000 + seed);
      const std::vector<double> areas = FaceAreas(s, Kinetic(k));
      double sum = 0;
      for (double x : areas) sum += x;
      EXPECT_NEAR(sum, kWidth * kHeight, 1e-9 * kWidth * kHeight);
      // Adding the final extents one by one, each splits at most (its vertices - 1) faces;
      // its vertices are its crossings of detected extents, its <= 2K hits and <= 2 border
      // ends.
      int detected_crossings = 0;
      for (int i = 0; i < n; ++i) {
        for (int j = i + 1; j < n; ++j) {
          const Vec2 d = s[i].p1 - s[i].p0, e = s[j].p1 - s[j].p0, r = s[j].p0 - s[i].p0;
          const double den = d.x() * e.y() - d.y() * e.x();
          if (std::abs(den) < 1e-12) continue;
          const double u = (r.x() * e.y() - r.y() * e.x()) / den;
          const double v = (r.x() * d.y() - r.y() * d.x()) / den;
          detected_crossings += u >= 0 && u <= 1 && v >= 0 && v <= 1;
        }
      }
      EXPECT_LE(static_cast<int>(areas.size()), 1 + detected_crossings + n * (2 * k + 1));
    }
  }
}

TEST(Kinetic, FullArrangementFallsBackPastTheSegmentCount) {
  const std::vector<LineSegment> s = RandomSegments(30, 7);
  ArrangementOptions o;
  o.full_max_segments = 29;
  ArrangementReport report;
  Arrangement a = BuildArrangement(s, kWidth, kHeight, o, &report);
  EXPECT_TRUE(report.fell_back);
  EXPECT_EQ(report.partition, PartitionKind::kKinetic);
  EXPECT_EQ(report.kinetic_hits, kFallbackKineticHits);
  BuildFaces(&a);
  std::string error;
  EXPECT_TRUE(Validate(a, &error)) << error;
  o.full_max_segments = 30;  // not past it
  BuildArrangement(s, kWidth, kHeight, o, &report);
  EXPECT_FALSE(report.fell_back);
  EXPECT_EQ(report.partition, PartitionKind::kFull);
}

TEST(Kinetic, PastTheSegmentCapOnlyTheLongestEnterThePartition) {
  // 2100 segments of 10-60 px in a 640 x 480 image (0.31 MP): the cap of 5000 per megapixel
  // is max(2000, 1536) = 2000, so the 100 shortest are left out and said so.
  constexpr int kW = 640, kH = 480, kN = 2100;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(0, kW - 1), y(0, kH - 1), len(10, 60),
      angle(0, 3.14159265358979);
  std::vector<LineSegment> s;
  for (int i = 0; i < kN; ++i) {
    const Vec2 c(x(rng), y(rng));
    const double a = angle(rng), l = len(rng) / 2;
    const Vec2 d(std::cos(a) * l, std::sin(a) * l);
    s.push_back({c - d, c + d});
  }
  ArrangementOptions o = Kinetic(2);
  o.max_segments_per_megapixel = 5000;
  ArrangementReport report;
  Arrangement a = BuildArrangement(s, kW, kH, o, &report);
  EXPECT_EQ(report.segment_cap, kMinSegmentCap);
  EXPECT_EQ(report.segments_left_out, kN - kMinSegmentCap);
  BuildFaces(&a);
  std::string error;
  EXPECT_TRUE(Validate(a, &error)) << error;
  // The segments the lines hold are the 2000 longest (ties in input order).
  std::vector<int> order(kN);
  for (int i = 0; i < kN; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](int i, int j) { return s[i].Length() > s[j].Length(); });
  std::vector<char> longest(kN, 0);
  for (int k = 0; k < kMinSegmentCap; ++k) longest[order[k]] = 1;
  int used = 0;
  for (int l = 0; l < a.NumLines(); ++l) {
    for (int i : a.line(LineId(l)).segments) {
      EXPECT_TRUE(longest[i]) << "segment " << i << " is not among the longest";
      ++used;
    }
  }
  EXPECT_EQ(used, kMinSegmentCap);
  // A larger cap (10000 per megapixel: 3072) takes all; 0 is no cap.
  o.max_segments_per_megapixel = 10000;
  BuildArrangement(s, kW, kH, o, &report);
  EXPECT_EQ(report.segment_cap, 3072);
  EXPECT_EQ(report.segments_left_out, 0);
  o.max_segments_per_megapixel = 0;
  BuildArrangement(s, kW, kH, o, &report);
  EXPECT_EQ(report.segment_cap, 0);
  EXPECT_EQ(report.segments_left_out, 0);
}

TEST(Kinetic, GrowthStopsAtTheKthHit) {
  // A vertical segment at x = 49.5 from y = 5 to 10 growing down through three full-width
  // horizontal lines at y = 20, 40, 60: its lower end stops on the K-th of them, its upper
  // end at the top border.
  const std::vector<LineSegment> s = {Seg(-0.5, 20, 99.5, 20), Seg(-0.5, 40, 99.5, 40),
                                      Seg(-0.5, 60, 99.5, 60), Seg(49.5, 5, 49.5, 10)};
  const arrangement_steps::ImageRect rect = arrangement_steps::ImageRect::Of(kWidth, kHeight);
  const auto lines = arrangement_steps::CollectLines(s, rect, ArrangementOptions{});
  ASSERT_EQ(lines.size(), 8u);
  const int v = 7;  // the shortest line comes last
  const double want_end[] = {20, 40, 60, 80.0};
  for (int k = 1; k <= 4; ++k) {
    SCOPED_TRACE(k);
    const arrangement_steps::KineticPartition p = arrangement_steps::GrowKinetic(lines, rect, k, 0.5);
    const Vec2 lo = lines[v].line.point + p.extents.lo[v] * lines[v].line.direction;
    const Vec2 hi = lines[v].line.point + p.extents.hi[v] * lines[v].line.direction;
    EXPECT_NEAR(std::min(lo.y(), hi.y()), -1.0, 1e-9);  // the border expanded by snap
    EXPECT_NEAR(std::max(lo.y(), hi.y()), want_end[k - 1], 1e-9);
  }
}

TEST(Kinetic, RejectsBadHits) {
  ArrangementOptions o = Kinetic(0);
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("kinetic_hits"), std::string::npos);
}

}  // namespace
}  // namespace lineseg
