#include "baselines/issa/issa_method.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/polygon_ops.h"

namespace lineseg {
namespace {

constexpr int kWidth = 384, kHeight = 288;
constexpr uint64_t kNoiseSeed = 2026;
// Sensor noise of 3 grey levels: realistic, well inside the homogeneity threshold.
constexpr double kNoiseSigma = 3.0;
// The ISSA lines are quantized to 1 px x 1 deg Hough cells and Canny puts an edge on either
// side of a drawn step, so outlines are off by ~1 px along each side: on a 60x131 px door
// that is up to ~5% of its area; 0.8 still fails if the door is merged with the wall
// (IoU < 0.1) or split in two (IoU ~0.5).
constexpr double kMinIoU = 0.8;

// A corridor frame in BGR: walls, a dark floor trapezoid towards a vanishing point (its
// top side is the far wall's floor line), and a door on the left wall touching nothing.
// The door is 60 px wide: its lintel and sill must reach min_votes (30) Hough votes through
// Canny's noise-broken edges; a 30-px door is lost by ISSA (its jambs alone cut a face
// spanning wall and door, which fails the homogeneity test).
struct Corridor {
  cv::Mat grey, yuv;
  MultiPolygon door, floor;
};

Corridor Draw() {
  cv::Mat bgr(kHeight, kWidth, CV_8UC3, cv::Scalar(170, 180, 190));
  const std::vector<cv::Point> floor = {{0, 287}, {150, 160}, {234, 160}, {383, 287}};
  cv::fillPoly(bgr, std::vector<std::vector<cv::Point>>{floor}, cv::Scalar(60, 70, 90));
  cv::rectangle(bgr, cv::Point(60, 40), cv::Point(119, 170), cv::Scalar(30, 60, 140), cv::FILLED);
  cv::Mat noise(bgr.size(), CV_16SC3);
  cv::RNG rng(kNoiseSeed);
  rng.fill(noise, cv::RNG::NORMAL, 0, kNoiseSigma);
  cv::add(bgr, noise, bgr, cv::noArray(), CV_8UC3);
  Corridor c;
  cv::cvtColor(bgr, c.grey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(bgr, c.yuv, cv::COLOR_BGR2YUV);
  c.door = {Polygon{{Vec2(59.5, 39.5), Vec2(119.5, 39.5), Vec2(119.5, 170.5), Vec2(59.5, 170.5)}, {}}};
  // fillPoly covers pixel centres on and inside the drawn outline: about 0.5 px outside it.
  c.floor = {Polygon{{Vec2(150, 159.5), Vec2(234, 159.5), Vec2(383.5, 287.5), Vec2(-0.5, 287.5)}, {}}};
  return c;
}

double BestIoU(const std::vector<Region>& regions, const MultiPolygon& truth) {
  double best = 0.0;
  for (const Region& r : regions) best = std::max(best, IoU(r.polygons, truth));
  return best;
}

TEST(IssaMethod, CorridorGivesItsDoorAndFloorFromBandLimitedHoughLines) {
  const Corridor c = Draw();
  const IssaMethodOptions options;
  const IssaMethodResult r = SegmentIssa(c.grey, c.yuv, options);
  ASSERT_TRUE(r.polygons.validation_error.empty()) << r.polygons.validation_error;
  for (const IssaLine& l : r.lines)
    EXPECT_TRUE(LiesInBands(l.segment.AngleRad() * 180.0 / 3.141592653589793, options.lines.bands));
  EXPECT_GE(BestIoU(r.polygons.regions, c.door), kMinIoU);
  EXPECT_GE(BestIoU(r.polygons.regions, c.floor), kMinIoU);
  // A sane count: door, floor, and the wall pieces the floor and door lines cut, not a
  // region per face.
  EXPECT_LE(r.polygons.regions.size(), 12u);
  EXPECT_GT(r.polygons.faces.size(), r.polygons.regions.size());
}

TEST(IssaMethod, RefusesBadOptionsAndImages) {
  const Corridor c = Draw();
  IssaMethodOptions options;
  options.lines.max_lines = 0;
  EXPECT_THROW(SegmentIssa(c.grey, c.yuv, options), Error);
  EXPECT_THROW(SegmentIssa(c.yuv, c.yuv, IssaMethodOptions()), Error);
}

}  // namespace
}  // namespace lineseg
