#include "segmenter/polygons/polygons.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace lineseg {
namespace {

// Random lines through two uniform points of a widened image, so that chords start and end
// on every border and some lines miss the image.
std::vector<LineSegment> RandomLines(std::mt19937* rng, int n, int width, int height) {
  std::uniform_real_distribution<double> ux(-0.2 * width, 1.2 * width);
  std::uniform_real_distribution<double> uy(-0.2 * height, 1.2 * height);
  std::vector<LineSegment> lines;
  for (int i = 0; i < n; ++i) lines.push_back({Vec2(ux(*rng), uy(*rng)), Vec2(ux(*rng), uy(*rng))});
  return lines;
}

// Bounded faces of an arrangement of lines in general position inside a convex region,
// counted from the lines alone: F = 1 + (number of chords) + (number of interior
// crossings). (Each chord splits the faces it crosses; a chord with k interior crossings
// adds k + 1 faces.)
int GeneralPositionFaceCount(const std::vector<LineSegment>& lines, int width, int height) {
  const double x0 = -0.5, y0 = -0.5, x1 = width - 0.5, y1 = height - 0.5;
  auto inside = [&](const Vec2& p) { return p.x() > x0 && p.x() < x1 && p.y() > y0 && p.y() < y1; };
  // A line crosses the open rectangle iff the corners are not all on one side of it.
  auto crosses_image = [&](const LineSegment& s) {
    const Vec2 d = s.p1 - s.p0;
    int pos = 0, neg = 0;
    for (const Vec2& c : ImageRectangle(width, height)) {
      const double side = d.x() * (c - s.p0).y() - d.y() * (c - s.p0).x();
      (side > 0 ? pos : neg)++;
    }
    return pos > 0 && neg > 0;
  };
  int chords = 0, crossings = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (!crosses_image(lines[i])) continue;
    ++chords;
    for (size_t j = i + 1; j < lines.size(); ++j) {
      if (!crosses_image(lines[j])) continue;
      const Vec2 a = lines[i].p0, da = lines[i].p1 - lines[i].p0;
      const Vec2 b = lines[j].p0, db = lines[j].p1 - lines[j].p0;
      const double den = da.x() * db.y() - da.y() * db.x();
      if (den == 0) continue;
      const double s = ((b - a).x() * db.y() - (b - a).y() * db.x()) / den;
      crossings += inside(a + s * da);
    }
  }
  return 1 + chords + crossings;
}

TEST(Polygons, RandomLinesInGeneralPositionMatchTheFaceCount) {
  // Tiny tolerances: random lines are in general position (no two crossings within 1e-6 px
  // with probability ~1 - 1e-9), so nothing is snapped and the count above is exact.
  ArrangementOptions options;
  options.merge_distance_px = 1e-5;
  options.snap_distance_px = 1e-6;
  ValidateOptions validate;
  validate.convexity_tolerance_px = 1e-6;
  constexpr unsigned kFirstSeed = 1000;
  for (unsigned seed = kFirstSeed; seed < kFirstSeed + 40; ++seed) {
    std::mt19937 rng(seed);
    const int n = 1 + static_cast<int>(seed % 37);
    const std::vector<LineSegment> lines = RandomLines(&rng, n, 384, 288);
    Arrangement a = BuildArrangement(lines, 384, 288, options);
    const std::vector<ConvexPolygon> faces = BuildFaces(&a);
    std::string error;
    ASSERT_TRUE(Validate(a, &error, validate)) << "seed " << seed << ": " << error;
    EXPECT_EQ(static_cast<int>(faces.size()), GeneralPositionFaceCount(lines, 384, 288))
        << "seed " << seed;
    EXPECT_EQ(a.NumVertices() - a.NumEdges() + a.NumFaces(), 2) << "seed " << seed;
  }
}

// Degenerate random sets: lines through a few shared anchor points (many concurrent
// lines), near-duplicates 0.05-2 px apart, near-parallel pairs, axis-aligned lines on
// pixel centres and pixel boundaries, lines on and near the borders.
std::vector<LineSegment> DegenerateLines(std::mt19937* rng, int width, int height) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<Vec2> anchors;
  for (int k = 0; k < 4; ++k) anchors.emplace_back(u01(*rng) * width, u01(*rng) * height);
  anchors.emplace_back(-0.5, -0.5);           // a corner
  anchors.emplace_back(width - 0.5, 20.0);    // a point on the right border
  std::vector<LineSegment> lines;
  const int n = 10 + static_cast<int>(u01(*rng) * 30);
  for (int i = 0; i < n; ++i) {
    const double kind = u01(*rng);
    const double angle = u01(*rng) * 3.14159265358979;
    const Vec2 d(std::cos(angle), std::sin(angle));
    if (kind < 0.4) {
      const Vec2& p = anchors[static_cast<int>(u01(*rng) * anchors.size()) % anchors.size()];
      lines.push_back({p - 30 * d, p + 30 * d});
    } else if (kind < 0.6 && !lines.empty()) {
      LineSegment s = lines[static_cast<int>(u01(*rng) * lines.size()) % lines.size()];
      const Vec2 dir = (s.p1 - s.p0).normalized();
      const Vec2 normal(-dir.y(), dir.x());
      const double offset = 0.05 + 2.0 * u01(*rng);
      const double twist = (u01(*rng) - 0.5) * 1e-3;  // radians, near-parallel
      const Vec2 c = 0.5 * (s.p0 + s.p1) + offset * normal;
      const Vec2 dt = dir + twist * normal;
      lines.push_back({c - 40 * dt, c + 40 * dt});
    } else if (kind < 0.8) {
      const double x = std::floor(u01(*rng) * width) + (u01(*rng) < 0.5 ? 0.0 : 0.5);
      const double y = std::floor(u01(*rng) * height) + (u01(*rng) < 0.5 ? 0.0 : 0.5);
      if (u01(*rng) < 0.5) {
        lines.push_back({Vec2(x, 0), Vec2(x, 10)});
      } else {
        lines.push_back({Vec2(0, y), Vec2(10, y)});
      }
    } else if (kind < 0.9) {
      const double inset = u01(*rng) * 1.5;
      lines.push_back({Vec2(-0.5 + inset, 0), Vec2(-0.5 + inset, 5)});
      lines.push_back({Vec2(0, height - 0.5 - inset), Vec2(5, height - 0.5 - inset)});
    } else {
      const Vec2 p(u01(*rng) * width, u01(*rng) * height);
      lines.push_back({p, p + 20 * d});
    }
  }
  return lines;
}

// Seeds of DegenerateLines (found by running it over seeds 2000..21999) whose arrangement
// once had an outer face that was not the image rectangle: a line running within the snap
// distance of a border had two consecutive vertices projected onto it, and its edge between
// them overlapped the border's own edges.
TEST(Polygons, LinesAlongABorderShareItsEdges) {
  for (unsigned seed : {4923u, 13575u, 14750u}) {
    std::mt19937 rng(seed);
    const std::vector<LineSegment> lines = DegenerateLines(&rng, 384, 288);
    Arrangement a = BuildArrangement(lines, 384, 288, ArrangementOptions{});
    BuildFaces(&a);
    std::string error;
    EXPECT_TRUE(Validate(a, &error)) << "seed " << seed << ": " << error;
    EXPECT_DOUBLE_EQ(a.face(a.OuterFace()).area, -384.0 * 288.0) << "seed " << seed;
  }
}

// Seeds of DegenerateLines (from seeds 2000..21999) where two short edges in a knot of
// nearly concurrent lines crossed without a vertex, so that V - E + F was 0, not 2, unless
// the old split_crossings was on. Stage 6 now snap rounds every partition (snap_round.h):
// planar whatever split_crossings says (it has no effect any more).
TEST(Polygons, EdgesThatCrossedBetweenSnappedVerticesArePlanar) {
  for (const bool split : {true, false}) {
    ArrangementOptions options;
    options.split_crossings = split;
    const std::vector<unsigned> seeds = {4829, 5146, 6895, 8420, 14586};
    for (unsigned seed : seeds) {
      std::mt19937 rng(seed);
      Arrangement a = BuildArrangement(DegenerateLines(&rng, 384, 288), 384, 288, options);
      BuildFaces(&a);
      std::string error;
      EXPECT_TRUE(Validate(a, &error)) << "seed " << seed << ": " << error;  // planarity too
      EXPECT_EQ(a.NumVertices() - a.NumEdges() + a.NumFaces(), 2) << "seed " << seed;
    }
  }
}

TEST(Polygons, DegenerateRandomLinesGiveAValidArrangement) {
  constexpr unsigned kFirstSeed = 2000;
  int total_faces = 0;
  for (unsigned seed = kFirstSeed; seed < kFirstSeed + 60; ++seed) {
    std::mt19937 rng(seed);
    const std::vector<LineSegment> lines = DegenerateLines(&rng, 384, 288);
    Arrangement a = BuildArrangement(lines, 384, 288, ArrangementOptions{});
    const std::vector<ConvexPolygon> faces = BuildFaces(&a);
    std::string error;
    ASSERT_TRUE(Validate(a, &error)) << "seed " << seed << ": " << error;
    EXPECT_EQ(a.NumVertices() - a.NumEdges() + a.NumFaces(), 2) << "seed " << seed;
    total_faces += static_cast<int>(faces.size());
  }
  EXPECT_GT(total_faces, 60 * 10);  // the sets are not trivially empty
}

TEST(Polygons, ValidatorCatchesBrokenLinks) {
  Arrangement a = BuildArrangement({{Vec2(49.5, 0), Vec2(49.5, 10)}}, 100, 80, {});
  BuildFaces(&a);
  std::string error;
  ASSERT_TRUE(Validate(a, &error)) << error;
  // Relink one half-edge to a wrong successor: next/prev stay mutually consistent (the
  // mutator keeps both sides) but the walk no longer closes properly.
  const HalfEdgeId h(0);
  const HalfEdgeId wrong = a.Next(a.Next(h));
  a.SetNext(h, wrong);
  EXPECT_FALSE(Validate(a, &error));
  EXPECT_FALSE(error.empty());
}

TEST(Polygons, ValidatorCatchesMissingFaces) {
  Arrangement a = BuildArrangement({}, 100, 80, {});
  std::string error;
  EXPECT_FALSE(Validate(a, &error));  // faces not built yet
  BuildFaces(&a);
  EXPECT_TRUE(Validate(a, &error)) << error;
}

}  // namespace
}  // namespace lineseg
