#include "segmenter/pipeline/polygon_stages.h"

#include <gtest/gtest.h>

#include <random>

#include "core/polygon_ops.h"

namespace lineseg {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 120;
// Seeded Gaussian sensor noise of 3 levels: realistic for an indoor camera and well inside
// the homogeneity threshold (sigma_w <= 12).
constexpr double kNoiseSigma = 3.0;
constexpr uint64_t kNoiseSeed = 77;

Polygon PixelRect(int x0, int y0, int x1, int y1) {  // pixels x0..x1, y0..y1 inclusive
  return {{Vec2(x0 - 0.5, y0 - 0.5), Vec2(x1 + 0.5, y0 - 0.5), Vec2(x1 + 0.5, y1 + 0.5),
           Vec2(x0 - 0.5, y1 + 0.5)},
          {}};
}

// A YUV image: background colour, then each rectangle filled with its colour, plus noise.
cv::Mat DrawYuv(const cv::Scalar& background,
                const std::vector<std::pair<cv::Rect, cv::Scalar>>& rects) {
  cv::Mat yuv(kHeight, kWidth, CV_8UC3, background);
  for (const auto& [r, c] : rects) yuv(r).setTo(c);
  cv::Mat noise(kHeight, kWidth, CV_16SC3);
  cv::RNG rng(kNoiseSeed);
  rng.fill(noise, cv::RNG::NORMAL, 0, kNoiseSigma);
  cv::Mat out;
  cv::add(yuv, noise, out, cv::noArray(), CV_8UC3);
  return out;
}

const Region* RegionCovering(const std::vector<Region>& regions, const MultiPolygon& truth,
                             double* best_iou) {
  const Region* best = nullptr;
  *best_iou = 0;
  for (const Region& r : regions) {
    const double iou = IoU(r.polygons, truth);
    if (iou > *best_iou) *best_iou = iou, best = &r;
  }
  return best;
}

// IoU for regions built from the true lines: the outline is exact up to Clipper's
// 1/1024 px rounding, so IoU is 1 - O(1e-5); 0.95 is the acceptance bound and
// leaves room only for a wrongly merged or split face (which costs >= 5%).
constexpr double kMinIoU = 0.95;

TEST(PolygonStages, WallWithADoorGivesTheWallAndTheDoor) {
  // Door: pixels x 60..99, y 40..119 (touching the floor border). Its three sides are the
  // detected lines, drawn exactly on the pixel boundaries.
  const cv::Mat yuv = DrawYuv(cv::Scalar(170, 120, 135),
                              {{cv::Rect(60, 40, 40, 80), cv::Scalar(70, 140, 110)}});
  const std::vector<LineSegment> lines = {{Vec2(59.5, 39.5), Vec2(59.5, 119.5)},
                                          {Vec2(99.5, 39.5), Vec2(99.5, 119.5)},
                                          {Vec2(59.5, 39.5), Vec2(99.5, 39.5)}};
  const PolygonStagesResult r = SegmentFromLines(lines, yuv, PolygonStagesOptions{});
  ASSERT_TRUE(r.validation_error.empty()) << r.validation_error;
  EXPECT_EQ(r.faces.size(), 6u);  // 3 lines, 2 crossings: 1 + 3 + 2
  ASSERT_EQ(r.regions.size(), 2u);
  const MultiPolygon door{PixelRect(60, 40, 99, 119)};
  const MultiPolygon wall = Difference({PixelRect(0, 0, kWidth - 1, kHeight - 1)}, door);
  double iou_wall = 0, iou_door = 0;
  const Region* w = RegionCovering(r.regions, wall, &iou_wall);
  const Region* d = RegionCovering(r.regions, door, &iou_door);
  EXPECT_GE(iou_wall, kMinIoU);
  EXPECT_GE(iou_door, kMinIoU);
  ASSERT_TRUE(w && d && w != d);
  EXPECT_EQ(w->faces, 5);  // the wall is 5 convex faces merged
  EXPECT_EQ(d->faces, 1);
  EXPECT_EQ(w->neighbours, std::vector<int>{d->id});
  EXPECT_EQ(d->neighbours, std::vector<int>{w->id});
  EXPECT_EQ(d->pixel_count, 40 * 80);
  EXPECT_NEAR(d->area, 40.0 * 80.0, 1e-9);
  // Mean colour: the drawn colour within 4 sigma of the mean of 3200 noisy pixels.
  EXPECT_NEAR(d->mean_yuv[0], 70.0, 4 * kNoiseSigma / std::sqrt(3200.0));
  // The door's outline is the 4-vertex rectangle (collinear vertices dropped).
  ASSERT_EQ(d->polygons.size(), 1u);
  EXPECT_EQ(d->polygons[0].outer.size(), 4u);
  EXPECT_GT(SignedArea(d->polygons[0].outer), 0.0);
}

TEST(PolygonStages, WallWithAWindowGivesARegionWithAHole) {
  const cv::Mat yuv = DrawYuv(cv::Scalar(160, 128, 128),
                              {{cv::Rect(50, 30, 60, 50), cv::Scalar(220, 110, 120)}});
  const std::vector<LineSegment> lines = {{Vec2(49.5, 29.5), Vec2(49.5, 79.5)},
                                          {Vec2(109.5, 29.5), Vec2(109.5, 79.5)},
                                          {Vec2(49.5, 29.5), Vec2(109.5, 29.5)},
                                          {Vec2(49.5, 79.5), Vec2(109.5, 79.5)}};
  const PolygonStagesResult r = SegmentFromLines(lines, yuv, PolygonStagesOptions{});
  ASSERT_TRUE(r.validation_error.empty()) << r.validation_error;
  ASSERT_EQ(r.regions.size(), 2u);
  const Region& wall = r.regions[0];  // sorted by decreasing area
  ASSERT_EQ(wall.polygons.size(), 1u);
  ASSERT_EQ(wall.polygons[0].holes.size(), 1u);
  EXPECT_GT(SignedArea(wall.polygons[0].outer), 0.0);
  EXPECT_LT(SignedArea(wall.polygons[0].holes[0]), 0.0);
  EXPECT_EQ(wall.polygons[0].holes[0].size(), 4u);
  const MultiPolygon window{PixelRect(50, 30, 109, 79)};
  EXPECT_GE(IoU(r.regions[1].polygons, window), kMinIoU);
  EXPECT_NEAR(Area(wall.polygons), kWidth * kHeight - 60.0 * 50.0, 1e-6);
}

// One colour everywhere, one vertical line at x = 79.5. Support decides the merge.
PolygonStagesResult TwoHalves(double segment_length) {
  const cv::Mat yuv = DrawYuv(cv::Scalar(128, 128, 128), {});
  return SegmentFromLines({{Vec2(79.5, -0.5), Vec2(79.5, -0.5 + segment_length)}}, yuv,
                          PolygonStagesOptions{});
}

TEST(PolygonStages, HalvesSeparatedByAnUnsupportedExtensionMerge) {
  // A 20 px segment on a 120 px edge: 17% support < min_support_fraction = 0.5.
  const PolygonStagesResult r = TwoHalves(20.0);
  EXPECT_EQ(r.faces.size(), 2u);
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_EQ(r.regions[0].faces, 2);
  EXPECT_EQ(r.region_faces[0].size(), 2u);
  EXPECT_EQ(r.regions[0].pixel_count, kWidth * kHeight);
  ASSERT_EQ(r.regions[0].polygons.size(), 1u);
  EXPECT_EQ(r.regions[0].polygons[0].outer.size(), 4u);  // the image rectangle
}

TEST(PolygonStages, HalvesSeparatedByASupportedEdgeStayApart) {
  const PolygonStagesResult r = TwoHalves(120.0);
  ASSERT_EQ(r.regions.size(), 2u);
  EXPECT_EQ(r.regions[0].neighbours, std::vector<int>{1});
  EXPECT_EQ(r.regions[0].pixel_count, 80 * kHeight);
}

TEST(PolygonStages, ConstantImageWithoutLinesIsOneRegion) {
  const cv::Mat yuv(kHeight, kWidth, CV_8UC3, cv::Scalar(90, 128, 128));
  const PolygonStagesResult r = SegmentFromLines({}, yuv, PolygonStagesOptions{});
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_NEAR(Area(r.regions[0].polygons), kWidth * kHeight, 1e-9);
  EXPECT_EQ(r.regions[0].mean_yuv, Eigen::Vector3d(90, 128, 128));
}

TEST(PolygonStages, OutlinesEqualTheClipperUnionOfTheirFaces) {
  // Random lines over a few colour blocks: many multi-face regions of odd shapes.
  for (unsigned seed = 400; seed < 410; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> ux(-20, kWidth + 20), uy(-20, kHeight + 20);
    std::vector<LineSegment> lines;
    for (int i = 0; i < 14; ++i) {
      // Short segments, so that many edges are unsupported extensions.
      const Vec2 p(ux(rng), uy(rng));
      const Vec2 q(ux(rng), uy(rng));
      lines.push_back({p, p + 0.3 * (q - p)});
    }
    const cv::Mat yuv = DrawYuv(cv::Scalar(100, 128, 128),
                                {{cv::Rect(0, 0, 80, 60), cv::Scalar(180, 128, 128)},
                                 {cv::Rect(80, 60, 80, 60), cv::Scalar(40, 150, 100)}});
    PolygonStagesOptions options;
    options.homogeneity.min_homogeneity = 0.0;  // keep every face: outlines of all kinds
    options.homogeneity.min_pixels = 1;
    const PolygonStagesResult r = SegmentFromLines(lines, yuv, options);
    ASSERT_TRUE(r.validation_error.empty()) << "seed " << seed << ": " << r.validation_error;
    int multi_face = 0;
    for (const Region& region : r.regions) {
      std::vector<MultiPolygon> parts;
      for (FaceId f : r.region_faces[region.id])
        parts.push_back({Polygon{r.faces[f.value].ring, {}}});
      const MultiPolygon clipper_union = Union(parts);
      // Clipper rounds to 1/1024 px: the IoU of equal shapes is 1 - O(perimeter/1024/area).
      EXPECT_GE(IoU(region.polygons, clipper_union), 1.0 - 1e-3) << "seed " << seed;
      EXPECT_NEAR(Area(region.polygons), region.area, 1e-6 * kWidth * kHeight);
      size_t holes = 0, clipper_holes = 0;
      for (const Polygon& p : region.polygons) holes += p.holes.size();
      for (const Polygon& p : clipper_union) clipper_holes += p.holes.size();
      EXPECT_EQ(holes, clipper_holes) << "seed " << seed;
      EXPECT_EQ(region.polygons.size(), clipper_union.size()) << "seed " << seed;
      multi_face += region.faces > 1;
    }
    EXPECT_GT(multi_face, 0) << "seed " << seed;
  }
}

TEST(Merge, RegionMeansStopAGradientFromChaining) {
  // Three strips with means 0, 10, 20 (Y), unsupported edges, equal pixel counts.
  Arrangement a = BuildArrangement({{Vec2(52.5, 0), Vec2(52.5, 1)}, {Vec2(105.5, 0), Vec2(105.5, 1)}},
                                   159, 120, {});
  const std::vector<ConvexPolygon> faces = BuildFaces(&a);
  ASSERT_EQ(faces.size(), 3u);
  std::vector<FaceStats> stats(3);
  for (int f = 0; f < 3; ++f) {
    const double cx = faces[f].ring[0].x() + faces[f].ring[1].x() + faces[f].ring[2].x();
    const double y = cx < 3 * 52.5 ? 0.0 : cx < 3 * 105.5 ? 10.0 : 20.0;
    stats[f].count = 100;
    stats[f].mean = Eigen::Vector3d(y, 128, 128);
    stats[f].sum = 100 * stats[f].mean;
    stats[f].kept = true;
  }
  MergeOptions o;
  o.max_colour_distance = 12.0;
  // Region means: {0,10} merge (D = 10) into mean 5; then |20 - 5| = 15 > 12.
  EXPECT_EQ(MergeFaces(a, stats, o).num_regions, 2);
  o.compare_region_means = false;  // pairwise: 0-10 and 10-20 both pass, one chain
  EXPECT_EQ(MergeFaces(a, stats, o).num_regions, 1);
  stats[1].kept = false;  // a rejected face separates the others
  EXPECT_EQ(MergeFaces(a, stats, o).num_regions, 2);
}

}  // namespace
}  // namespace lineseg
