#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "baselines/pixel_segmenters/felzenszwalb.h"
#include "baselines/pixel_segmenters/label_regions.h"
#include "baselines/pixel_segmenters/meanshift.h"
#include "core/error.h"
#include "core/polygon_ops.h"

namespace lineseg {
namespace {

// Region methods smooth and snap borders by a pixel or so; over rectangles 64 px wide the
// IoU stays above 0.95 (a 1-px error on a 64x144 rectangle costs ~3%).
constexpr double kMinIoU = 0.95;

struct ThreeRectangles {
  cv::Mat bgr;
  std::vector<MultiPolygon> truth;
};

// Three flat colour rectangles tiling a 192x144 image side by side. (Felzenszwalb's
// smoothing strips along the two 144-px borders are below its default min_size_px and are
// merged; see felzenszwalb.h.)
ThreeRectangles DrawThreeRectangles() {
  ThreeRectangles t;
  t.bgr = cv::Mat(144, 192, CV_8UC3);
  const cv::Scalar colours[3] = {{40, 60, 200}, {60, 170, 40}, {200, 90, 90}};
  for (int i = 0; i < 3; ++i) {
    t.bgr(cv::Rect(64 * i, 0, 64, 144)).setTo(colours[i]);
    const double x0 = 64 * i - 0.5, x1 = 64 * (i + 1) - 0.5;
    t.truth.push_back(MultiPolygon{
        Polygon{{Vec2(x0, -0.5), Vec2(x1, -0.5), Vec2(x1, 143.5), Vec2(x0, 143.5)}, {}}});
  }
  return t;
}

void ExpectRegionsMatch(const std::vector<Region>& regions, const ThreeRectangles& t) {
  ASSERT_EQ(regions.size(), 3u);
  for (size_t i = 0; i < t.truth.size(); ++i) {
    double best = 0.0;
    for (const Region& r : regions) best = std::max(best, IoU(r.polygons, t.truth[i]));
    EXPECT_GE(best, kMinIoU) << "rectangle " << i;
  }
}

TEST(Felzenszwalb, ThreeFlatRectanglesGiveThreeRegions) {
  const ThreeRectangles t = DrawThreeRectangles();
  const cv::Mat labels = FelzenszwalbLabels(t.bgr, FelzenszwalbOptions());
  ASSERT_EQ(labels.type(), CV_32SC1);
  ExpectRegionsMatch(RegionsFromLabels(labels, cv::Mat()), t);
}

TEST(MeanShift, ThreeFlatRectanglesGiveThreeRegions) {
  const ThreeRectangles t = DrawThreeRectangles();
  const cv::Mat labels = MeanShiftLabels(t.bgr, MeanShiftOptions());
  ASSERT_EQ(labels.type(), CV_32SC1);
  ExpectRegionsMatch(RegionsFromLabels(labels, cv::Mat()), t);
}

TEST(MeanShift, SmallRegionsAreMergedAway) {
  // Seeded salt on a flat image: every speck is below min_region_px and must vanish into
  // the background, leaving one region.
  cv::Mat bgr(96, 128, CV_8UC3, cv::Scalar(120, 120, 120));
  cv::RNG rng(777);
  for (int i = 0; i < 40; ++i)
    bgr.at<cv::Vec3b>(rng.uniform(0, 96), rng.uniform(0, 128)) = cv::Vec3b(255, 0, 255);
  MeanShiftOptions options;
  options.max_pyramid_level = 0;
  const cv::Mat labels = MeanShiftLabels(bgr, options);
  double lo, hi;
  cv::minMaxLoc(labels, &lo, &hi);
  EXPECT_EQ(lo, 0.0);
  EXPECT_EQ(hi, 0.0);
}

TEST(RegionMethods, CheckRefusesOutOfRangeOptionsByName) {
  std::string error;
  FelzenszwalbOptions f;
  f.k = -1;
  EXPECT_FALSE(f.Check(&error));
  EXPECT_NE(error.find("felzenszwalb.k"), std::string::npos) << error;
  EXPECT_THROW(FelzenszwalbLabels(cv::Mat(8, 8, CV_8UC3, cv::Scalar(0)), f), Error);
  MeanShiftOptions m;
  m.colour_radius = 0;
  EXPECT_FALSE(m.Check(&error));
  EXPECT_NE(error.find("meanshift.colour_radius"), std::string::npos) << error;
  EXPECT_THROW(MeanShiftLabels(cv::Mat(8, 8, CV_8UC1, cv::Scalar(0)), MeanShiftOptions()),
               Error);
}

}  // namespace
}  // namespace lineseg
