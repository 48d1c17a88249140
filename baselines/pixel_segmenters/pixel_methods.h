#pragma once
// The pixel-based region methods end to end: label image, then regions in the paper's
// shape (baselines/pixel_segmenters/label_regions.h), with the time of each step.

#include <opencv2/core.hpp>
#include <vector>

#include "baselines/pixel_segmenters/felzenszwalb.h"
#include "baselines/pixel_segmenters/label_regions.h"
#include "baselines/pixel_segmenters/meanshift.h"

namespace lineseg {

struct PixelRegionsResult {
  cv::Mat labels;                   // CV_32SC1, the method's labels
  std::vector<Region> regions;  // RegionsFromLabels(labels, yuv)
  double ms_segment = 0.0;           // wall-clock time of the label image
  double ms_regions = 0.0;           // wall-clock time of outlines, means and neighbours
};

// `bgr` is CV_8UC3; `yuv` (CV_8UC3, same size) gives the regions' mean colours. Throw Error
// on invalid options or images.
PixelRegionsResult SegmentFelzenszwalb(const cv::Mat& bgr, const cv::Mat& yuv,
                                       const FelzenszwalbOptions& options);
PixelRegionsResult SegmentMeanShift(const cv::Mat& bgr, const cv::Mat& yuv,
                                    const MeanShiftOptions& options);

}  // namespace lineseg
