#pragma once
// Noise of an 8-bit image, for the adaptive thresholds of stages 2 and 8 (issue 11):
//   sigma_n = median |(I * N)(x)| / (6 * 0.6745),   N = [1 -2 1; -2 4 -2; 1 -2 1]
//   over the interior pixels of an 8-bit channel (Immerkaer's Laplacian-difference
//   operator, J. Immerkaer, "Fast noise variance estimation", CVIU 64(2), 1996, with the
//   median instead of the mean so that edges and texture, a minority of the pixels, do
//   not count). For white noise of sigma, I * N has standard deviation 6 sigma (the sum of
//   the squared weights is 36) and the median of its absolute value is 0.6745 times that.
//   A noiseless 8-bit image gives 0 (quantisation makes most responses exactly 0).

#include <opencv2/core.hpp>

namespace lineseg {

// sigma_n of one 8-bit channel (formula above) [grey levels]; 0 for images smaller than
// 3x3. `channel` is CV_8UC1, or CV_8UC3 of which channel 0 is used. Throws Error on
// another type. One pass over the pixels and a 4081-bin histogram.
double EstimateNoiseSigma(const cv::Mat& channel);

}  // namespace lineseg
