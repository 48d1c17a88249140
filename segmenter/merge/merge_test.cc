#include "segmenter/merge/merge.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "segmenter/polygons/polygons.h"

namespace lineseg {
namespace {

// Three faces side by side in a 120 x 60 image, cut by the full-height lines x = 39.5 and
// x = 79.5 (so both inner edges lie on detected segments and are supported). Faces are
// reported left to right; each holds 40 x 60 pixels.
struct ThreeStrips {
  Arrangement arrangement;
  std::vector<ConvexPolygon> faces;
  std::vector<int> left_to_right;  // face ids by x
};

ThreeStrips MakeThreeStrips() {
  ThreeStrips t;
  const std::vector<LineSegment> lines = {{Vec2(39.5, -0.5), Vec2(39.5, 59.5)},
                                          {Vec2(79.5, -0.5), Vec2(79.5, 59.5)}};
  t.arrangement = BuildArrangement(lines, 120, 60, ArrangementOptions{});
  t.faces = BuildFaces(&t.arrangement);
  for (int f = 0; f < static_cast<int>(t.faces.size()); ++f) t.left_to_right.push_back(f);
  auto centre_x = [&](int f) {
    double x = 0;
    for (const Vec2& p : t.faces[f].ring) x += p.x();
    return x / t.faces[f].ring.size();
  };
  std::sort(t.left_to_right.begin(), t.left_to_right.end(),
            [&](int a, int b) { return centre_x(a) < centre_x(b); });
  return t;
}

// Marks every inner edge (both faces bounded) unsupported, as if no segment lay on it.
void RemoveSupport(Arrangement* a) {
  for (int e = 0; e < a->NumEdges(); ++e) {
    const HalfEdgeId h(2 * e);
    const bool inner = a->face(a->Face(h)).bounded && a->face(a->Face(Arrangement::Twin(h))).bounded;
    if (inner) a->SetSupport(h, 0.0, false);
  }
}

// Statistics of a face of 2400 pixels with mean luminance y (U = V = 128).
FaceStats Stats(double y, bool kept = true) {
  FaceStats s;
  s.count = 2400;
  s.mean = Eigen::Vector3d(y, 128, 128);
  s.sum = s.mean * static_cast<double>(s.count);
  s.kept = kept;
  return s;
}

std::vector<FaceStats> StatsLeftToRight(const ThreeStrips& t, const std::vector<FaceStats>& lr) {
  std::vector<FaceStats> stats(t.faces.size());
  for (size_t i = 0; i < lr.size(); ++i) stats[t.left_to_right[i]] = lr[i];
  return stats;
}

TEST(Merge, ColourDistanceIsTheWeightedEuclideanDistance) {
  MergeOptions o;
  o.weight_y = 4.0;  // sqrt(4 * 3^2 + 1 * 4^2 + 1 * 0^2) = sqrt(52)
  EXPECT_DOUBLE_EQ(ColourDistance({10, 4, 0}, {13, 0, 0}, o), std::sqrt(52.0));
  EXPECT_DOUBLE_EQ(ColourDistance({1, 2, 3}, {1, 2, 3}, o), 0.0);
}

TEST(Merge, ASupportedEdgeIsNeverMergedAcross) {
  const ThreeStrips t = MakeThreeStrips();
  ASSERT_EQ(t.faces.size(), 3u);
  const MergeResult r =
      MergeFaces(t.arrangement, StatsLeftToRight(t, {Stats(100), Stats(100), Stats(100)}),
                 MergeOptions{});
  EXPECT_EQ(r.num_regions, 3);
  EXPECT_EQ(r.num_merges, 0);
}

TEST(Merge, SimilarFacesAcrossAnUnsupportedEdgeMergeAndDifferentOnesDoNot) {
  ThreeStrips t = MakeThreeStrips();
  RemoveSupport(&t.arrangement);
  MergeOptions o;
  o.max_colour_distance = 40.0;
  // 100 | 130 | 200: the first pair is 30 apart (merged), the second 70 (kept apart).
  const MergeResult r =
      MergeFaces(t.arrangement, StatsLeftToRight(t, {Stats(100), Stats(130), Stats(200)}), o);
  EXPECT_EQ(r.num_regions, 2);
  EXPECT_EQ(r.num_merges, 1);
  const std::vector<int>& lr = t.left_to_right;
  EXPECT_EQ(r.region_of_face[lr[0]], r.region_of_face[lr[1]]);
  EXPECT_NE(r.region_of_face[lr[1]], r.region_of_face[lr[2]]);
  // Regions are numbered by their smallest face id.
  const int smallest = std::min(lr[0], lr[1]);
  EXPECT_EQ(r.region_of_face[smallest], smallest < lr[2] ? 0 : 1);
}

// 100 | 130 | 160 with the threshold 40: each pair is 30 apart. The paper's pairwise rule
// chains all three into one region; with region means, whichever pair merges first (the
// tie goes to the smaller edge id), its mean (115 or 145) is 45 from the third face, so
// the gradient stops there.
TEST(Merge, RegionMeansStopASlowGradientFromChaining) {
  ThreeStrips t = MakeThreeStrips();
  RemoveSupport(&t.arrangement);
  const std::vector<FaceStats> stats =
      StatsLeftToRight(t, {Stats(100), Stats(130), Stats(160)});
  MergeOptions pairwise;
  pairwise.compare_region_means = false;
  EXPECT_EQ(MergeFaces(t.arrangement, stats, pairwise).num_regions, 1);
  MergeOptions region_means;
  region_means.compare_region_means = true;
  EXPECT_EQ(MergeFaces(t.arrangement, stats, region_means).num_regions, 2);
}

TEST(Merge, AFaceThatFailedHomogeneityBelongsToNoRegion) {
  ThreeStrips t = MakeThreeStrips();
  RemoveSupport(&t.arrangement);
  const MergeResult r = MergeFaces(
      t.arrangement, StatsLeftToRight(t, {Stats(100), Stats(100, false), Stats(100)}),
      MergeOptions{});
  EXPECT_EQ(r.region_of_face[t.left_to_right[1]], -1);
  EXPECT_EQ(r.num_regions, 2);  // the outer two are not adjacent: no merge
  EXPECT_EQ(r.num_merges, 0);
}

TEST(Merge, OptionsOutOfRangeAreRefusedByName) {
  MergeOptions o;
  o.max_colour_distance = -1;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("merge.max_colour_distance"), std::string::npos) << error;
  o = MergeOptions{};
  o.weight_y = o.weight_u = o.weight_v = 0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("merge.weight_y"), std::string::npos) << error;
}

}  // namespace
}  // namespace lineseg
