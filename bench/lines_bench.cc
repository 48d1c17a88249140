// Google Benchmark of line detection, single thread (cv::setNumThreads(1)): the paper's
// detector (stages 1-5, DetectPaperLinesInImage from the grey image, smoothing included)
// against OpenCV's EDLines (ximgproc EdgeDrawing), LSD (imgproc) and FLD (ximgproc), and
// stage 2 alone (DetectEdges, and cv::Canny as the reference), on the same frames in the
// same run. Frames: the
// first kFrames York Urban training photos at full size (640x480) when LINESEG_YORK_DIR
// holds them, else a drawn corridor-like frame. One iteration processes every frame;
// items_per_second is images per second.
//
//   build/release/bench/lines_bench [--benchmark_filter=Paper] [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>
#include <vector>

#include "core/file_io.h"
#include "core/image_io.h"
#include "segmenter/lines/paper_lines.h"
#include "segmenter/preprocess/preprocess.h"

namespace lineseg {
namespace {

constexpr int kFrames = 5;

cv::Mat DrawnCorridor() {
  cv::Mat grey(480, 640, CV_8UC1, cv::Scalar(185));
  const std::vector<cv::Point> floor = {{0, 479}, {250, 270}, {390, 270}, {639, 479}};
  cv::fillPoly(grey, std::vector<std::vector<cv::Point>>{floor}, cv::Scalar(70));
  const std::vector<cv::Point> ceiling = {{0, 0}, {250, 150}, {390, 150}, {639, 0}};
  cv::fillPoly(grey, std::vector<std::vector<cv::Point>>{ceiling}, cv::Scalar(225));
  cv::rectangle(grey, cv::Point(90, 110), cv::Point(150, 380), cv::Scalar(60), cv::FILLED);
  cv::rectangle(grey, cv::Point(480, 120), cv::Point(540, 370), cv::Scalar(60), cv::FILLED);
  return grey;
}

const std::vector<cv::Mat>& Frames() {
  static const std::vector<cv::Mat> frames = [] {
    cv::setNumThreads(1);
    std::vector<cv::Mat> out;
    const std::filesystem::path dir = LINESEG_YORK_DIR;
    std::vector<std::filesystem::path> files = ListFilesWithExtension(dir, ".jpg");
    if (files.size() > kFrames) files.resize(kFrames);
    PreprocessOptions grey_only;
    grey_only.smoothing_sigma_px = 0.0;
    grey_only.compute_yuv = false;
    for (const auto& file : files) out.push_back(Preprocess(ReadImage(file), grey_only).grey);
    if (out.empty()) out.push_back(DrawnCorridor());
    return out;
  }();
  return frames;
}

template <typename Detect>
void RunOverFrames(benchmark::State& state, Detect detect) {
  cv::setNumThreads(1);
  const std::vector<cv::Mat>& frames = Frames();
  size_t lines = 0;
  for (auto _ : state) {
    lines = 0;
    for (const cv::Mat& grey : frames) lines += detect(grey);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * frames.size()));
  state.counters["lines_per_image"] = static_cast<double>(lines) / frames.size();
}

void BM_PaperLines(benchmark::State& state) {
  const PaperLineOptions options;
  RunOverFrames(state, [&](const cv::Mat& grey) {
    return DetectPaperLinesInImage(grey, options).segments.size();
  });
}

void BM_EDLines(benchmark::State& state) {
  cv::Ptr<cv::ximgproc::EdgeDrawing> ed = cv::ximgproc::createEdgeDrawing();
  RunOverFrames(state, [&](const cv::Mat& grey) {
    std::vector<cv::Vec4f> lines;
    ed->detectEdges(grey);
    ed->detectLines(lines);
    return lines.size();
  });
}

void BM_LSD(benchmark::State& state) {
  cv::Ptr<cv::LineSegmentDetector> lsd = cv::createLineSegmentDetector(cv::LSD_REFINE_STD);
  RunOverFrames(state, [&](const cv::Mat& grey) {
    std::vector<cv::Vec4f> lines;
    lsd->detect(grey, lines);
    return lines.size();
  });
}

void BM_FLD(benchmark::State& state) {
  cv::Ptr<cv::ximgproc::FastLineDetector> fld = cv::ximgproc::createFastLineDetector();
  RunOverFrames(state, [&](const cv::Mat& grey) {
    std::vector<cv::Vec4f> lines;
    fld->detect(grey, lines);
    return lines.size();
  });
}

// Stage 2 alone with the paper detector's defaults: DetectEdges (our Canny, the same
// map as cv::Canny) and cv::Canny itself (reference).
void BM_DetectEdges(benchmark::State& state) {
  const PaperLineOptions options;
  RunOverFrames(state, [&](const cv::Mat& grey) {
    return static_cast<size_t>(DetectEdges(grey, options.edges).rows > 0);
  });
}

void BM_CvCanny(benchmark::State& state) {
  const PaperLineOptions options;
  RunOverFrames(state, [&](const cv::Mat& grey) {
    cv::Mat edges;
    cv::Canny(grey, edges, options.edges.low_threshold, options.edges.high_threshold,
              options.edges.aperture_size, options.edges.l2_gradient);
    return static_cast<size_t>(1);
  });
}

BENCHMARK(BM_PaperLines)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EDLines)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LSD)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FLD)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DetectEdges)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CvCanny)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lineseg

BENCHMARK_MAIN();
