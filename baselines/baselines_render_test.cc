// The baselines on a rendered corridor (scenegen's test corridor, 384x288, default camera
// effects): each gives a sane number of regions, the ISSA lines lie in their bands, and
// the big surfaces are found. Loose bounds; the evaluation scores them strictly.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "baselines/issa/issa_method.h"
#include "baselines/pixel_segmenters/pixel_methods.h"
#include "core/polygon_ops.h"
#include "scenegen/render/renderer.h"
#include "scenegen/testing/test_worlds.h"
#include "segmenter/preprocess/preprocess.h"

namespace lineseg {
namespace {

constexpr double kDegPerRad = 57.29577951308232;
// MakeCorridor's object ids (see scenegen/testing/test_worlds.h): 1 floor, 2 ceiling,
// 6 the nearest door on the left wall (the largest door in CorridorCamera's view).
constexpr int kCeilingId = 2;
constexpr int kNearDoorId = 6;
// Loose bounds: the surface is found as one region covering most of it (a sliver or a
// region spilling over the wall scores < 0.3). Measured at the time of writing: issa 0.54
// for the door; felzenszwalb 0.93 / 0.75 and meanshift 1.00 / 0.99 for door / ceiling.
// The floor is tiled: every method breaks it up (IoU 0.2-0.35), so it is not asserted here.
constexpr double kMinIoUIssaDoor = 0.4;
constexpr double kMinIoURegionMethods = 0.5;

struct RenderedCorridor {
  cv::Mat bgr;
  cv::Mat ids;  // CV_16U object ids (1 = floor, see MakeCorridor)
  PreprocessedImage pre;
};

const RenderedCorridor& Corridor() {
  static const RenderedCorridor c = [] {
    scenegen::Renderer renderer;
    const scenegen::World world = scenegen::testing::MakeCorridor({});
    const scenegen::RenderedView view =
        renderer.Render(world, scenegen::testing::CorridorCamera(), scenegen::CameraEffects{});
    RenderedCorridor out;
    out.bgr = view.image;
    out.ids = view.ids;
    out.pre = Preprocess(view.image, PreprocessOptions{});
    return out;
  }();
  return c;
}

// Best-region pixel IoU for every object of the corridor, for the log.
std::string IoUsOfObjects(const std::vector<MultiPolygon>& regions, const cv::Mat& ids);

// Pixel IoU of the best region against the pixels of object `id`.
double BestPixelIoU(const std::vector<MultiPolygon>& regions, const cv::Mat& ids, int id) {
  const cv::Mat truth = ids == id;
  double best = 0.0;
  for (const MultiPolygon& r : regions) {
    cv::Mat mask(ids.size(), CV_32SC1, cv::Scalar(0));
    RasterizeMultiPolygon(r, 1, &mask);
    const cv::Mat m = mask == 1;
    const double inter = cv::countNonZero(m & truth), uni = cv::countNonZero(m | truth);
    if (uni > 0) best = std::max(best, inter / uni);
  }
  return best;
}

std::string IoUsOfObjects(const std::vector<MultiPolygon>& regions, const cv::Mat& ids) {
  std::string text;
  double lo, hi;
  cv::minMaxLoc(ids, &lo, &hi);
  for (int id = 1; id <= static_cast<int>(hi); ++id) {
    if (cv::countNonZero(ids == id) == 0) continue;
    char buf[32];
    std::snprintf(buf, sizeof(buf), " %d:%.2f", id, BestPixelIoU(regions, ids, id));
    text += buf;
  }
  return text;
}

TEST(BaselinesOnRenderedCorridor, IssaLinesLieInTheirBandsAndRegionsAreSane) {
  const RenderedCorridor& c = Corridor();
  IssaMethodOptions options;
  // This test checks ISSA's lines and that its regions can isolate the near door. With the
  // suite-tuned merge default (40 levels, segmenter/README.md) the door's colour is close
  // enough to the wall's that they merge across an unsupported edge on this corridor (door
  // IoU 0.24, measured); the tighter 12-level merge isolates it.
  options.polygons.merge.max_colour_distance = 12.0;
  const IssaMethodResult r = SegmentIssa(c.pre.grey, c.pre.yuv, options);
  ASSERT_TRUE(r.polygons.validation_error.empty()) << r.polygons.validation_error;
  EXPECT_GE(r.lines.size(), 10u);
  EXPECT_LE(static_cast<int>(r.lines.size()), options.lines.max_lines);
  for (const IssaLine& l : r.lines)
    EXPECT_TRUE(LiesInBands(l.segment.AngleRad() * kDegPerRad, options.lines.bands))
        << l.segment.AngleRad() * kDegPerRad;
  std::vector<MultiPolygon> outlines;
  for (const Region& region : r.polygons.regions) outlines.push_back(region.polygons);
  std::printf("issa: %zu lines, %zu faces, %zu regions, IoU per object%s\n", r.lines.size(),
              r.polygons.faces.size(), outlines.size(), IoUsOfObjects(outlines, c.ids).c_str());
  EXPECT_GE(outlines.size(), 3u);
  EXPECT_LE(outlines.size(), 150u);
  EXPECT_GE(BestPixelIoU(outlines, c.ids, kNearDoorId), kMinIoUIssaDoor);
}

void ExpectSanePartition(const PixelRegionsResult& r, const char* method) {
  const RenderedCorridor& c = Corridor();
  std::vector<MultiPolygon> outlines;
  double area = 0.0;
  for (const Region& region : r.regions) {
    outlines.push_back(region.polygons);
    area += Area(region.polygons);
  }
  const double floor_iou = BestPixelIoU(outlines, c.ids, 1);
  std::printf("%s: %zu regions, floor IoU %.3f, IoU per object%s\n", method, outlines.size(),
              floor_iou, IoUsOfObjects(outlines, c.ids).c_str());
  // Pixel regions partition the image exactly.
  EXPECT_EQ(area, static_cast<double>(c.bgr.total())) << method;
  EXPECT_GE(outlines.size(), 3u) << method;
  EXPECT_LE(outlines.size(), 500u) << method;
  EXPECT_GE(BestPixelIoU(outlines, c.ids, kNearDoorId), kMinIoURegionMethods) << method;
  EXPECT_GE(BestPixelIoU(outlines, c.ids, kCeilingId), kMinIoURegionMethods) << method;
}

TEST(BaselinesOnRenderedCorridor, FelzenszwalbPartitionsTheFrame) {
  const RenderedCorridor& c = Corridor();
  ExpectSanePartition(SegmentFelzenszwalb(c.bgr, c.pre.yuv, FelzenszwalbOptions()),
                      "felzenszwalb");
}

TEST(BaselinesOnRenderedCorridor, MeanShiftPartitionsTheFrame) {
  const RenderedCorridor& c = Corridor();
  ExpectSanePartition(SegmentMeanShift(c.bgr, c.pre.yuv, MeanShiftOptions()), "meanshift");
}

}  // namespace
}  // namespace lineseg
