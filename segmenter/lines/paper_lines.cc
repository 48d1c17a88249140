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

LineDetection DetectPaperLines(const cv::Mat& grey, const PaperLineOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (grey.empty() || grey.type() != CV_8UC1) {
    throw Error("DetectPaperLines: expected a non-empty CV_8UC1 grey image, got type " +
                std::to_string(grey.type()) + " (run Preprocess first)");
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
  out.fits = MergeCollinear(FitChains(out.chains, options.fit), options.fit);
  out.segments.reserve(out.fits.size());
  for (const FittedSegment& f : out.fits) out.segments.push_back(f.segment);
  out.ms_fit = MsSince(t);
  return out;
}

LineDetection DetectPaperLinesInImage(const cv::Mat& image, const PaperLineOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  PreprocessOptions preprocess = options.preprocess;
  preprocess.compute_yuv = false;
  const auto t = Clock::now();
  const PreprocessedImage pre = Preprocess(image, preprocess);
  const double ms_preprocess = MsSince(t);
  LineDetection out = DetectPaperLines(pre.grey, options);
  out.ms_preprocess = ms_preprocess;
  return out;
}

}  // namespace lineseg
