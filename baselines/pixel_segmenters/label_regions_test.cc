#include "baselines/pixel_segmenters/label_regions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/polygon_ops.h"

namespace lineseg {
namespace {

// Outlines run on half-integer coordinates, sums of products of halves: exact in double.
constexpr double kExact = 0.0;

// The ring rotated to start at its smallest vertex (by y, then x), for exact comparison
// independent of where tracing started.
Ring Canonical(Ring ring) {
  const auto less = [](const Vec2& a, const Vec2& b) {
    return a.y() != b.y() ? a.y() < b.y() : a.x() < b.x();
  };
  std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end(), less), ring.end());
  return ring;
}

// A rectangle of pixels [x0, x1] x [y0, y1] (inclusive) as a positive pixel-border ring.
Ring PixelRect(int x0, int y0, int x1, int y1) {
  return {Vec2(x0 - 0.5, y0 - 0.5), Vec2(x1 + 0.5, y0 - 0.5), Vec2(x1 + 0.5, y1 + 0.5),
          Vec2(x0 - 0.5, y1 + 0.5)};
}

Ring Reversed(Ring r) {
  std::reverse(r.begin(), r.end());
  return r;
}

void ExpectRingEq(const Ring& actual, const Ring& expected, const char* what) {
  const Ring a = Canonical(actual), e = Canonical(expected);
  ASSERT_EQ(a.size(), e.size()) << what;
  for (size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i], e[i]) << what << ", vertex " << i << ": (" << a[i].transpose()
                          << ") expected (" << e[i].transpose() << ")";
}

TEST(RegionsFromLabels, SquareWithAHole) {
  // 10x10: background 0, a 6x6 square of label 1 at pixels [2,7]^2 with a 2x2 hole of
  // label 2 at [4,5]^2.
  cv::Mat labels(10, 10, CV_32SC1, cv::Scalar(0));
  labels(cv::Rect(2, 2, 6, 6)).setTo(1);
  labels(cv::Rect(4, 4, 2, 2)).setTo(2);
  std::vector<int> values;
  const std::vector<Region> regions = RegionsFromLabels(labels, cv::Mat(), &values);
  ASSERT_EQ(regions.size(), 3u);

  const Region& square = regions[1];
  EXPECT_EQ(values[1], 1);
  EXPECT_EQ(square.area, 32);
  EXPECT_EQ(square.pixel_count, 32);
  EXPECT_EQ(square.faces, 0);
  ASSERT_EQ(square.polygons.size(), 1u);
  ExpectRingEq(square.polygons[0].outer, PixelRect(2, 2, 7, 7), "square outer");
  ASSERT_EQ(square.polygons[0].holes.size(), 1u);
  ExpectRingEq(square.polygons[0].holes[0], Reversed(PixelRect(4, 4, 5, 5)), "square hole");
  EXPECT_GT(SignedArea(square.polygons[0].outer), 0.0);
  EXPECT_LT(SignedArea(square.polygons[0].holes[0]), 0.0);
  EXPECT_NEAR(Area(square.polygons), 32.0, kExact);
  EXPECT_EQ(square.neighbours, (std::vector<int>{0, 2}));

  const Region& background = regions[0];
  EXPECT_EQ(background.area, 64);
  ASSERT_EQ(background.polygons.size(), 1u);
  ExpectRingEq(background.polygons[0].outer, PixelRect(0, 0, 9, 9), "background outer");
  ASSERT_EQ(background.polygons[0].holes.size(), 1u);
  ExpectRingEq(background.polygons[0].holes[0], Reversed(PixelRect(2, 2, 7, 7)),
               "background hole");
  EXPECT_EQ(background.neighbours, (std::vector<int>{1}));

  EXPECT_EQ(regions[2].area, 4);
  EXPECT_TRUE(regions[2].polygons[0].holes.empty());
  EXPECT_EQ(regions[2].neighbours, (std::vector<int>{1}));
}

TEST(RegionsFromLabels, TwoTouchingRectanglesKeepTheirLabelValues) {
  cv::Mat labels(5, 10, CV_32SC1, cv::Scalar(7));
  labels(cv::Rect(0, 0, 4, 5)).setTo(5);
  std::vector<int> values;
  const std::vector<Region> regions = RegionsFromLabels(labels, cv::Mat(), &values);
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_EQ(values, (std::vector<int>{5, 7}));
  ASSERT_EQ(regions[0].polygons.size(), 1u);
  ASSERT_EQ(regions[1].polygons.size(), 1u);
  ExpectRingEq(regions[0].polygons[0].outer, PixelRect(0, 0, 3, 4), "left");
  ExpectRingEq(regions[1].polygons[0].outer, PixelRect(4, 0, 9, 4), "right");
  EXPECT_EQ(regions[0].area, 20);
  EXPECT_EQ(regions[1].area, 30);
  EXPECT_EQ(regions[0].neighbours, (std::vector<int>{1}));
  EXPECT_EQ(regions[1].neighbours, (std::vector<int>{0}));
}

TEST(RegionsFromLabels, DiagonalPixelsAreSeparatePiecesSharingACorner) {
  // 1 0
  // 0 1   each label is two 4-connected pieces that touch at the centre corner (0.5, 0.5).
  cv::Mat labels = (cv::Mat_<int>(2, 2) << 1, 0, 0, 1);
  std::vector<int> values;
  const std::vector<Region> regions = RegionsFromLabels(labels, cv::Mat(), &values);
  ASSERT_EQ(regions.size(), 2u);
  for (const Region& r : regions) {
    ASSERT_EQ(r.polygons.size(), 2u) << "label " << values[r.id];
    EXPECT_EQ(r.polygons[0].outer.size(), 4u);
    EXPECT_EQ(r.polygons[1].outer.size(), 4u);
    EXPECT_NEAR(Area(r.polygons), 2.0, kExact);
  }
  ExpectRingEq(regions[1].polygons[0].outer, PixelRect(0, 0, 0, 0), "label 1, first piece");
  ExpectRingEq(regions[1].polygons[1].outer, PixelRect(1, 1, 1, 1), "label 1, second piece");
  EXPECT_EQ(regions[0].neighbours, (std::vector<int>{1}));
}

TEST(RegionsFromLabels, CavityOpenThroughADiagonalGapIsNoHole) {
  // Label 1 encloses the 0 at (1, 1) except for the diagonal gap at (2, 2)-(3, 3): with
  // 4-connected regions the background is 8-connected, so (1, 1) reaches the outside and
  // label 1's single ring touches itself at the gap's corner.
  cv::Mat labels = (cv::Mat_<int>(4, 4) << 1, 1, 1, 0,
                                            1, 0, 1, 0,
                                            1, 1, 0, 0,
                                            0, 0, 0, 0);
  std::vector<int> values;
  const std::vector<Region> regions = RegionsFromLabels(labels, cv::Mat(), &values);
  ASSERT_EQ(regions.size(), 2u);
  const Region& ring = regions[1];
  ASSERT_EQ(ring.polygons.size(), 1u);
  EXPECT_TRUE(ring.polygons[0].holes.empty());
  EXPECT_NEAR(Area(ring.polygons), 7.0, kExact);
  EXPECT_EQ(ring.area, 7);
  // The background is two 4-connected pieces: the cavity pixel and the rest.
  ASSERT_EQ(regions[0].polygons.size(), 2u);
  EXPECT_NEAR(Area(regions[0].polygons), 9.0, kExact);
}

TEST(RegionsFromLabels, MeanYuvIsThePerRegionMean) {
  cv::Mat labels(4, 4, CV_32SC1, cv::Scalar(0));
  labels(cv::Rect(0, 0, 2, 4)).setTo(1);
  cv::Mat yuv(4, 4, CV_8UC3, cv::Scalar(10, 20, 30));
  yuv(cv::Rect(0, 0, 2, 4)).setTo(cv::Scalar(100, 110, 120));
  yuv.at<cv::Vec3b>(0, 3) = cv::Vec3b(18, 20, 30);  // region 0's Y mean: (7*10 + 18) / 8 = 11
  const std::vector<Region> regions = RegionsFromLabels(labels, yuv);
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_DOUBLE_EQ(regions[0].mean_yuv.x(), 11.0);
  EXPECT_DOUBLE_EQ(regions[0].mean_yuv.y(), 20.0);
  EXPECT_DOUBLE_EQ(regions[1].mean_yuv.z(), 120.0);
}

TEST(RegionsFromLabels, OutlinesRasterizeBackToTheirPixelsOnSeededBlobs) {
  // Blobby labels from thresholded smoothed noise (fixed seed): many shapes, holes, islands
  // in holes, diagonal contacts. Every outline must have the pixel count as its area and
  // rasterize (pixel centres inside) to exactly its label's pixels.
  cv::Mat noise(60, 80, CV_32FC1);
  cv::RNG rng(4242);
  rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.5);
  cv::Mat labels(noise.size(), CV_32SC1);
  double lo, hi;
  cv::minMaxLoc(noise, &lo, &hi);
  for (int y = 0; y < noise.rows; ++y)
    for (int x = 0; x < noise.cols; ++x)
      labels.at<int>(y, x) = std::min(3, static_cast<int>((noise.at<float>(y, x) - lo) /
                                                          (hi - lo) * 4.0));
  std::vector<int> values;
  const std::vector<Region> regions = RegionsFromLabels(labels, cv::Mat(), &values);
  ASSERT_EQ(regions.size(), 4u);
  long total = 0;
  int holes = 0, pieces = 0;
  for (const Region& r : regions) {
    EXPECT_NEAR(Area(r.polygons), static_cast<double>(r.area), kExact) << "label " << values[r.id];
    EXPECT_EQ(r.area, cv::countNonZero(labels == values[r.id]));
    EXPECT_EQ(r.pixel_count, static_cast<int64_t>(r.area));
    total += r.pixel_count;
    for (const Polygon& p : r.polygons) {
      holes += static_cast<int>(p.holes.size());
      ++pieces;
      for (const Vec2& v : p.outer) {
        EXPECT_EQ(v.x() - std::floor(v.x()), 0.5);
        EXPECT_EQ(v.y() - std::floor(v.y()), 0.5);
      }
    }
    cv::Mat raster(labels.size(), CV_32SC1, cv::Scalar(-1));
    RasterizeMultiPolygon(r.polygons, values[r.id], &raster);
    EXPECT_EQ(cv::countNonZero((raster == values[r.id]) != (labels == values[r.id])), 0)
        << "label " << values[r.id];
  }
  EXPECT_EQ(total, labels.rows * labels.cols);
  // The seed is chosen so the case is not trivial.
  EXPECT_GT(pieces, 10);
  EXPECT_GT(holes, 2);
}

TEST(RegionsFromLabels, RefusesBadInput) {
  EXPECT_THROW(RegionsFromLabels(cv::Mat(), cv::Mat()), Error);
  EXPECT_THROW(RegionsFromLabels(cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)), cv::Mat()), Error);
  EXPECT_THROW(RegionsFromLabels(cv::Mat(4, 4, CV_32SC1, cv::Scalar(0)),
                                 cv::Mat(3, 4, CV_8UC3, cv::Scalar(0))),
               Error);
}

}  // namespace
}  // namespace lineseg
