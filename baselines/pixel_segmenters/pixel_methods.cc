#include "baselines/pixel_segmenters/pixel_methods.h"

#include <chrono>

#include "core/timer.h"

namespace lineseg {
namespace {

template <typename LabelFn>
PixelRegionsResult Run(const cv::Mat& yuv, LabelFn labels_of) {
  PixelRegionsResult result;
  auto t0 = SteadyClock::now();
  result.labels = labels_of();
  result.ms_segment = MsSince(t0);
  t0 = SteadyClock::now();
  result.regions = RegionsFromLabels(result.labels, yuv);
  result.ms_regions = MsSince(t0);
  return result;
}

}  // namespace

PixelRegionsResult SegmentFelzenszwalb(const cv::Mat& bgr, const cv::Mat& yuv,
                                       const FelzenszwalbOptions& options) {
  return Run(yuv, [&] { return FelzenszwalbLabels(bgr, options); });
}

PixelRegionsResult SegmentMeanShift(const cv::Mat& bgr, const cv::Mat& yuv,
                                    const MeanShiftOptions& options) {
  return Run(yuv, [&] { return MeanShiftLabels(bgr, options); });
}

}  // namespace lineseg
