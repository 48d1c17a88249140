#include "segmenter/lines/paper_lines.h"

#include <chrono>

#include "core/error.h"
#include "core/timer.h"

namespace lineseg {

namespace {

using Clock = SteadyClock;

}  // namespace

bool PaperLineOptions::Check(std::string* error) const {
  return preprocess.Check(error) && edges.Check(error) && thinning.Check(error) &&
         chains.Check(error) && fit.Check(error);
}

namespace {

// The fitted pieces of the chroma planes (EdgeOptions::chroma_gain): each chroma plane of
// `yuv` stretched about 128, smoothed like the grey image, through the same stages 2-4;
// their edge maps are joined into `edges` (for the panels only). The pieces join the grey
// image's before the collinear merge, which takes the duplicates of a boundary seen in
// several planes back to one segment. The grey image's own chains are untouched, so chroma
// can add segments but not break the grey ones. Measured (2026-12-23, segmenter/
// MEASUREMENTS.md): joining the chroma maps into the grey map before thinning lowered the
// York recall (0.808 -> 0.772: offset JPEG chroma edges widened the grey ones); joining
// the U and V maps before one thinning saved no time (the Canny passes are the cost) and
// did a little worse than a pass per plane (training mean IoU 0.671 against 0.676); the
// planes at half resolution (2 x 2 averages, pieces mapped back) cut this stage on York
// from 15.0 to 10.3 ms but gave more, shorter pieces, so stage 6 rose from 21.4 to 27.0 ms,
// and the training and default-suite IoU fell (0.673 -> 0.670, 0.759 -> 0.740).
std::vector<FittedSegment> ChromaPieces(const cv::Mat& yuv, const PaperLineOptions& options,
                                        cv::Mat* edges) {
  const double g = options.edges.chroma_gain;
  EdgeOptions chroma_edges = options.edges;
  chroma_edges.noise_low_factor = options.edges.chroma_noise_low_factor;
  chroma_edges.noise_high_factor = options.edges.chroma_noise_high_factor;
  std::vector<FittedSegment> pieces;
  for (int channel = 1; channel <= 2; ++channel) {
    cv::Mat plane, stretched;
    cv::extractChannel(yuv, plane, channel);
    plane.convertTo(stretched, CV_8U, g, 128.0 * (1.0 - g));
    const cv::Mat map =
        DetectEdges(SmoothGrey(stretched, options.preprocess.smoothing_sigma_px), chroma_edges);
    cv::bitwise_or(*edges, map, *edges);
    const std::vector<FittedSegment> fits =
        FitChains(FindPointChains(ThinEdges(map, options.thinning), options.chains), options.fit);
    pieces.insert(pieces.end(), fits.begin(), fits.end());
  }
  return pieces;
}

}  // namespace

LineDetection DetectPaperLines(const cv::Mat& grey, const PaperLineOptions& options,
                               const cv::Mat& yuv) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (grey.empty() || grey.type() != CV_8UC1) {
    throw Error("DetectPaperLines: expected a non-empty CV_8UC1 grey image, got type " +
                std::to_string(grey.type()) + " (run Preprocess first)");
  }
  const bool chroma = options.edges.chroma_gain > 0 && !yuv.empty();
  if (chroma && (yuv.type() != CV_8UC3 || yuv.size() != grey.size())) {
    throw Error("DetectPaperLines: the YUV image for the chroma edges must be CV_8UC3 of the "
                "grey image's size");
  }
  LineDetection out;
  auto t = Clock::now();
  out.edges = DetectEdges(grey, options.edges);
  out.ms_edges = MsSince(t);

  t = Clock::now();
  out.thinned = ThinEdges(out.edges, options.thinning);
  out.ms_thinning = MsSince(t);

  t = Clock::now();
  out.chains = FindPointChains(out.thinned, options.chains);
  out.ms_chains = MsSince(t);

  t = Clock::now();
  std::vector<FittedSegment> pieces = FitChains(out.chains, options.fit);
  if (chroma) {
    const std::vector<FittedSegment> more = ChromaPieces(yuv, options, &out.edges);
    pieces.insert(pieces.end(), more.begin(), more.end());
  }
  out.fits = MergeCollinear(std::move(pieces), options.fit);
  out.segments.reserve(out.fits.size());
  for (const FittedSegment& f : out.fits) out.segments.push_back(f.segment);
  out.ms_fit = MsSince(t);
  return out;
}

LineDetection DetectPaperLinesInImage(const cv::Mat& image, const PaperLineOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  PreprocessOptions preprocess = options.preprocess;
  preprocess.compute_yuv = options.edges.chroma_gain > 0;  // YUV only for chroma edges
  const auto t = Clock::now();
  const PreprocessedImage pre = Preprocess(image, preprocess);
  const double ms_preprocess = MsSince(t);
  LineDetection out = DetectPaperLines(pre.grey, options, pre.yuv);
  out.ms_preprocess = ms_preprocess;
  return out;
}

}  // namespace lineseg
