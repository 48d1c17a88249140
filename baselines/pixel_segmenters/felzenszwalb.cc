#include "baselines/pixel_segmenters/felzenszwalb.h"

#include <opencv2/ximgproc/segmentation.hpp>
#include <sstream>

#include "core/error.h"

namespace lineseg {

bool FelzenszwalbOptions::Check(std::string* error) const {
  std::ostringstream e;
  if (!(sigma_px >= 0.0 && sigma_px <= 20.0))
    e << "felzenszwalb.sigma_px = " << sigma_px << " must be in [0, 20]";
  else if (!(k > 0.0))
    e << "felzenszwalb.k = " << k << " must be > 0";
  else if (min_size_px < 1)
    e << "felzenszwalb.min_size_px = " << min_size_px << " must be >= 1";
  if (e.str().empty()) return true;
  if (error) *error = e.str();
  return false;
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
