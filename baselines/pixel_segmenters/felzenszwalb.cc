#include "baselines/pixel_segmenters/felzenszwalb.h"

#include <opencv2/ximgproc/segmentation.hpp>
#include <sstream>

#include "core/error.h"
#include "core/option_checks.h"

namespace lineseg {

bool FelzenszwalbOptions::Check(std::string* error) const {
  LINESEG_OPTION_IN("felzenszwalb", sigma_px, 0.0, 20.0);
  LINESEG_OPTION_GT("felzenszwalb", k, 0.0);
  LINESEG_OPTION_GE("felzenszwalb", min_size_px, 1);
  return true;
}

cv::Mat FelzenszwalbLabels(const cv::Mat& bgr, const FelzenszwalbOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw Error("felzenszwalb: the input must be a non-empty 8-bit BGR image");
  cv::Ptr<cv::ximgproc::segmentation::GraphSegmentation> segmenter =
      cv::ximgproc::segmentation::createGraphSegmentation(options.sigma_px,
                                                           static_cast<float>(options.k),
                                                           options.min_size_px);
  cv::Mat labels;
  segmenter->processImage(bgr, labels);
  return labels;
}

}  // namespace lineseg
