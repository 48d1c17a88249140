#pragma once
// Stage 2: Canny edges, exactly OpenCV's cv::Canny.
//
// For the default Sobel aperture 3 the edge map is computed by our own implementation
// (edges.cc: one pass over three rolling rows, non-maximum suppression without branches
// so that the compiler vectorises it), which gives cv::Canny's map pixel for pixel (tested
// on noise, plateaus, drawn lines and tiny images with both norms) in about half its time
// on the York Urban photos. It runs on one thread, where cv::Canny splits the rows over
// OpenCV's threads: on the 2-core build machine it still beat cv::Canny at 2 threads
// (640x480 York photos, median 1.3 vs 1.6 ms), on many cores cv::Canny would be faster.
// Apertures 5 and 7 call cv::Canny.
//
// Canny's hysteresis thresholds are in units of the gradient magnitude cv::Canny computes
// from its Sobel aperture. With aperture 3 an axis-aligned step of h grey levels has
// magnitude 4h (the Sobel weights 1+2+1 times the difference h across two pixels), before
// any smoothing; a Gaussian of sigma s spreads the step and lowers the peak to
// 4h (Phi(1.5/s) - Phi(-0.5/s)), Phi the normal CDF (0.62 of 4h at s = 1).
//
// Two ways of choosing them:
//  * kAbsolute: low_threshold / high_threshold are used as given.
//  * kMedianRelative: the thresholds scale with the image's contrast,
//        low  = max(min_low_threshold, low_ratio  * m),
//        high = max(min_low_threshold * high_ratio / low_ratio, high_ratio * m),
//    where m is the median of the gradient magnitude over all pixels (the typical
//    magnitude of the image's texture and noise: most pixels are not on edges). The floor
//    keeps a clean or nearly flat image, whose median is 0 or tiny, from turning its
//    noise into edges; on such images the rule reduces to the floor's thresholds.

#include <opencv2/core.hpp>
#include <string>

namespace lineseg {

enum class CannyThresholdMode { kAbsolute, kMedianRelative };

struct EdgeOptions {
  // How the thresholds are chosen (see above). Default kAbsolute: on the York Urban
  // photos the relative rule gave no better recall for its extra gradient pass
  // (numbers in segmenter/README.md).
  CannyThresholdMode mode = CannyThresholdMode::kAbsolute;

  // Absolute hysteresis thresholds, in gradient-magnitude units (see above). A pixel
  // with magnitude above `high_threshold` starts an edge, one above `low_threshold`
  // continues it. Defaults 20 / 60 (steps of about 8 and 24 grey levels after the default
  // smoothing) measured on York Urban (segmenter/README.md): 40 / 100 lost 0.09 of the
  // recall. Canny suggests high = 2..3 x low.
  double low_threshold = 20.0;
  double high_threshold = 60.0;

  // kMedianRelative: thresholds as multiples of the median gradient magnitude.
  double low_ratio = 1.0;
  double high_ratio = 2.5;
  // kMedianRelative: lower bound of the low threshold (gradient units), so that a flat,
  // noisy image does not produce edges from its noise.
  double min_low_threshold = 10.0;

  // Sobel aperture of cv::Canny: 3, 5 or 7. Larger apertures smooth more but scale the
  // magnitude (thresholds must then grow roughly 4x per step).
  int aperture_size = 3;

  // Use the L2 gradient norm sqrt(Gx^2 + Gy^2) instead of |Gx| + |Gy|. The L2 norm is
  // isotropic (the L1 norm overstates diagonal edges by up to sqrt 2); cost is small.
  bool l2_gradient = true;

  // Noise floor of the thresholds (issue 11; 0 = off, the default): with sigma_n the noise
  // of the grey image Canny sees (core/noise.h, measured after the smoothing) and
  // e = max(0, sigma_n - noise_free_sigma) the part of it above a clean camera's,
  //     low  = max(low,  noise_low_factor  * e),
  //     high = max(high, noise_high_factor * e),
  // applied after `mode` chose low and high. The gradient of white noise of sigma_n has
  // a magnitude of a few sigma_n (Sobel's x response alone has standard deviation
  // sqrt(12) sigma_n on unsmoothed noise), so a factor of about 10 for high keeps noise
  // from starting edges; on clean frames sigma_n is 0-1 and the floor does nothing.
  // [gradient units per grey level of noise], >= 0.
  double noise_low_factor = 0.0;
  double noise_high_factor = 0.0;
  // noise_free_sigma above [grey levels, >= 0]: noise up to it leaves the thresholds alone.
  double noise_free_sigma = 0.0;

  // Chroma edges (issue 11; 0 = off, the default and the paper's: edges of the grey image
  // only). With g = chroma_gain > 0 and a colour image, stages 2-4 (this Canny with the same
  // thresholds, thinning, chains, fits) also run on the two chroma planes of YUV, each
  // smoothed like the grey image and stretched about its neutral value,
  // U' = 128 + g (U - 128) (8-bit saturation); their fitted pieces join the grey image's
  // before the collinear merge of stage 5 (segmenter/lines/paper_lines.cc), which takes a
  // boundary seen in two planes back to one segment. A boundary between two surfaces of one
  // luma and different hue (a green wall against a grey pillar, a door's frame) has no grey
  // step but a chroma step. BT.601's U and V span about 0.44 and 0.62 of Y's range for the
  // same colours, so g of 2-3 puts a hue step on a par with a luma step of the same visual
  // size. Dimensionless, [0, 20].
  double chroma_gain = 0.0;
  // The noise floor above for the chroma planes (in place of noise_low_factor and
  // noise_high_factor there; sigma_n measured on each stretched, smoothed plane): the gain
  // stretches a plane's noise with its steps, so a noisy frame's chroma planes turn their
  // noise into edges unless the thresholds follow it. [gradient units per level], >= 0;
  // 0 = off.
  double chroma_noise_low_factor = 0.0;
  double chroma_noise_high_factor = 0.0;

  bool Check(std::string* error) const;
};

struct EdgeThresholds {
  double low = 0.0;
  double high = 0.0;
};

// The thresholds `options` gives for this image (computes the gradient median for
// kMedianRelative).
EdgeThresholds ChooseEdgeThresholds(const cv::Mat& grey, const EdgeOptions& options);

// Edge map of a CV_8UC1 image: CV_8UC1, 255 on edge pixels, 0 elsewhere. Throws
// lineseg::Error for another image type or invalid options.
cv::Mat DetectEdges(const cv::Mat& grey, const EdgeOptions& options);

}  // namespace lineseg
