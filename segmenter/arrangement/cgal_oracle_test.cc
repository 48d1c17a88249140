// CGAL (exact predicates and exact constructions) as the oracle of stage 6's face counts
// (issue 16). Tests only: CGAL is never linked into the library.
//
//  1. Lines in general position (no two within 0.05 rad, every crossing at least 2 px from
//     every other line and from the borders, the lines' border points at least 2 px from
//     each other and from the corners): nothing merges or
//     snaps, so the bounded faces of the full arrangement must be exactly those of CGAL's
//     arrangement of the exact chords (CGAL clips each line to the image rectangle), and
//     1 + lines + crossings (every chord spans the rectangle).
//  2. Random and degenerate sets (line_sets_for_test.h): CGAL's arrangement of our own output
//     edges has exactly our V, E and F (unbounded face included) -- any two edges crossing or
//     touching without a shared vertex would add vertices, edges and faces.
//
// ctest runs LINESEG_CGAL_SETS sets of each (default 300); the measured one-off runs 3000:
//   LINESEG_CGAL_SETS=3000 build/release/segmenter/test_segmenter_arrangement_cgal

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "segmenter/arrangement/arrangement.h"
#include "segmenter/arrangement/line_sets_for_test.h"
#include "segmenter/polygons/polygons.h"

namespace lineseg {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = CGAL::Arr_segment_traits_2<Kernel>;
using CgalArrangement = CGAL::Arrangement_2<Traits>;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;

struct Counts {
  size_t vertices, edges, faces;
};

Counts CountsOf(const CgalArrangement& a) {
  return {a.number_of_vertices(), a.number_of_edges(), a.number_of_faces()};
}

// The four sides of the image rectangle [-0.5, W - 0.5] x [-0.5, H - 0.5].
std::vector<Segment> RectangleSides(int width, int height) {
  const Point p00(-0.5, -0.5), p10(width - 0.5, -0.5), p11(width - 0.5, height - 0.5),
      p01(-0.5, height - 0.5);
  return {Segment(p00, p10), Segment(p10, p11), Segment(p11, p01), Segment(p01, p00)};
}

// Lines in general position (see the header comment) in a width x height image; false when
// the draw is not.
bool GeneralPosition(std::mt19937_64* rng, int width, int height,
                     std::vector<LineSegment>* lines) {
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(*rng); };
  const int n = std::uniform_int_distribution<int>(1, 25)(*rng);
  const double x0 = -0.5, y0 = -0.5, x1 = width - 0.5, y1 = height - 0.5;
  std::vector<Vec2> p, d;
  for (int i = 0; i < n; ++i) {
    const double angle = uniform(0, M_PI);
    p.emplace_back(uniform(x0 + 5, x1 - 5), uniform(y0 + 5, y1 - 5));
    d.emplace_back(std::cos(angle), std::sin(angle));
  }
  auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double s = cross(d[i], d[j]);
      if (std::abs(s) < std::sin(0.05)) return false;
      const Vec2 c = p[i] + cross(p[j] - p[i], d[j]) / s * d[i];
      const bool inside = c.x() > x0 && c.x() < x1 && c.y() > y0 && c.y() < y1;
      if (!inside) {
        // Outside, but not so near the rectangle that a snapped vertex could reach it.
        const double dx = std::max({x0 - c.x(), 0.0, c.x() - x1});
        const double dy = std::max({y0 - c.y(), 0.0, c.y() - y1});
        if (std::hypot(dx, dy) < 2.0) return false;
        continue;
      }
      if (std::min({c.x() - x0, x1 - c.x(), c.y() - y0, y1 - c.y()}) < 2.0) return false;
      for (int k = 0; k < n; ++k) {
        if (k != i && k != j && std::abs(cross(d[k], c - p[k])) < 2.0) return false;
      }
    }
  }
  // Where the lines meet the border: at least 2 px from each other and from the corners
  // (else the snapping joins two border vertices, and a corner triangle or a sliver along
  // the border rightly vanishes).
  std::vector<Vec2> ends = {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
  for (int i = 0; i < n; ++i) {
    double lo = -1e9, hi = 1e9;  // Liang-Barsky on [x0, x1] x [y0, y1]
    for (int k = 0; k < 2; ++k) {
      const double pk = k ? p[i].y() : p[i].x(), dk = k ? d[i].y() : d[i].x();
      const double mn = k ? y0 : x0, mx = k ? y1 : x1;
      if (std::abs(dk) < 1e-12) continue;
      double a = (mn - pk) / dk, b = (mx - pk) / dk;
      if (a > b) std::swap(a, b);
      lo = std::max(lo, a);
      hi = std::min(hi, b);
    }
    ends.push_back(p[i] + lo * d[i]);
    ends.push_back(p[i] + hi * d[i]);
  }
  for (size_t a = 0; a < ends.size(); ++a) {
    for (size_t b = std::max<size_t>(a + 1, 4); b < ends.size(); ++b) {
      if ((ends[a] - ends[b]).norm() < 2.0) return false;
    }
  }
  for (int i = 0; i < n; ++i) lines->push_back({p[i] - 10 * d[i], p[i] + 10 * d[i]});
  return true;
}

TEST(CgalOracle, GeneralPositionFaceCountsEqualCgals) {
  const int count = test_sets::SetCount("LINESEG_CGAL_SETS", 300);
  std::mt19937_64 rng(test_sets::kSeed);
  int checked = 0, draws = 0;
  while (checked < count) {
    ++draws;
    const int width = draws % 2 ? 640 : 197, height = draws % 2 ? 480 : 157;
    std::vector<LineSegment> lines;
    if (!GeneralPosition(&rng, width, height, &lines)) continue;
    ++checked;
    // CGAL: each line (through two exact points) clipped exactly to the rectangle.
    const Kernel::Iso_rectangle_2 rect(Point(-0.5, -0.5), Point(width - 0.5, height - 0.5));
    std::vector<Segment> segments = RectangleSides(width, height);
    for (const LineSegment& l : lines) {
      const Kernel::Line_2 line(Point(l.p0.x(), l.p0.y()), Point(l.p1.x(), l.p1.y()));
      const auto chord = CGAL::intersection(line, rect);
      ASSERT_TRUE(chord);
      const Segment* s = boost::get<Segment>(&*chord);
      ASSERT_NE(s, nullptr);
      segments.push_back(*s);
    }
    CgalArrangement cgal;
    CGAL::insert(cgal, segments.begin(), segments.end());
    Arrangement ours = BuildArrangement(lines, width, height, ArrangementOptions{});
    const std::vector<ConvexPolygon> faces = BuildFaces(&ours);
    // Bounded faces of CGAL: all but the unbounded one.
    ASSERT_EQ(faces.size(), cgal.number_of_faces() - 1)
        << "draw " << draws << ": " << lines.size() << " lines in " << width << "x" << height;
    // Known answer: every chord spans the rectangle, so each line adds 1 face and each
    // crossing inside 1 more.
    const size_t crossings = cgal.number_of_vertices() - 4 - 2 * lines.size();
    EXPECT_EQ(faces.size(), 1 + lines.size() + crossings) << "draw " << draws;
  }
  std::printf("cgal oracle: %d general-position sets (%d draws) match\n", checked, draws);
}

TEST(CgalOracle, OurEdgesFormCgalsArrangementUnchanged) {
  const int count = test_sets::SetCount("LINESEG_CGAL_SETS", 300);
  ArrangementOptions full, kinetic;
  kinetic.partition = PartitionKind::kKinetic;
  int mismatches = 0;
  for (int i = 0; i < count; ++i) {
    const test_sets::Kind kind = test_sets::KindOf(i);
    if (kind == test_sets::Kind::kThousands) continue;  // CGAL's exact sweep would take minutes
    const test_sets::LineSet set = test_sets::MakeSet(kind, i);
    for (const ArrangementOptions* options : {&full, &kinetic}) {
      Arrangement ours = BuildArrangement(set.segments, set.width, set.height, *options);
      BuildFaces(&ours);
      std::vector<Segment> segments;
      for (int e = 0; e < ours.NumEdges(); ++e) {
        const Vec2& p = ours.OriginPosition(HalfEdgeId(2 * e));
        const Vec2& q = ours.DestPosition(HalfEdgeId(2 * e));
        segments.emplace_back(Point(p.x(), p.y()), Point(q.x(), q.y()));
      }
      CgalArrangement cgal;
      CGAL::insert(cgal, segments.begin(), segments.end());
      const Counts c = CountsOf(cgal);
      const bool same = c.vertices == static_cast<size_t>(ours.NumVertices()) &&
                        c.edges == static_cast<size_t>(ours.NumEdges()) &&
                        c.faces == static_cast<size_t>(ours.NumFaces());
      if (!same && ++mismatches <= 10) {
        ADD_FAILURE() << set.name << " (" << set.width << "x" << set.height << ", "
                      << (options == &full ? "full" : "kinetic") << "): CGAL V E F "
                      << c.vertices << " " << c.edges << " " << c.faces << ", ours "
                      << ours.NumVertices() << " " << ours.NumEdges() << " " << ours.NumFaces();
      }
    }
  }
  std::printf("cgal oracle: %d sets x 2 partitions, %d mismatches\n", count, mismatches);
  EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace lineseg
