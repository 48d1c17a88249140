// Google Benchmark of the Manhattan-frame stage (segmenter/manhattan) alone, beyond the line
// stage: the paper's lines (default options) of every York Urban training photo at full
// size (640x480) are detected once, then each iteration estimates the frame of every photo.
// "per_image_us" is the mean time of one photo; items_per_second is photos per second.
// Without the York data a drawn corridor's lines are used. Single thread.
//
//   build/release/bench/manhattan_bench [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/file_io.h"
#include "core/image_io.h"
#include "segmenter/lines/paper_lines.h"
#include "segmenter/manhattan/manhattan.h"
#include "segmenter/preprocess/preprocess.h"

namespace lineseg {
namespace {

struct Frame {
  std::vector<LineSegment> lines;
  int width, height;
};

cv::Mat DrawnCorridor() {
  cv::Mat bgr(480, 640, CV_8UC3, cv::Scalar(185, 185, 185));
  const std::vector<cv::Point> floor = {{0, 479}, {250, 270}, {390, 270}, {639, 479}};
  cv::fillPoly(bgr, std::vector<std::vector<cv::Point>>{floor}, cv::Scalar(70, 70, 70));
  cv::rectangle(bgr, cv::Point(90, 110), cv::Point(150, 380), cv::Scalar(60, 60, 60),
                cv::FILLED);
  return bgr;
}

const std::vector<Frame>& Frames() {
  static const std::vector<Frame> frames = [] {
    cv::setNumThreads(1);
    std::vector<cv::Mat> images;
    for (const auto& file : ListFilesWithExtension(LINESEG_YORK_DIR, ".jpg"))
      images.push_back(ReadImage(file));
    if (images.empty()) images.push_back(DrawnCorridor());
    std::vector<Frame> out;
    const PaperLineOptions options;
    for (const cv::Mat& image : images) {
      const PreprocessedImage pre = Preprocess(image, options.preprocess);
      out.push_back({DetectPaperLines(pre.grey, options).segments, image.cols, image.rows});
    }
    return out;
  }();
  return frames;
}

void RunManhattan(benchmark::State& state, const ManhattanOptions& options) {
  const std::vector<Frame>& frames = Frames();
  for (auto _ : state) {
    for (const Frame& f : frames) {
      ManhattanResult r = EstimateManhattanFrame(f.lines, f.width, f.height, options);
      benchmark::DoNotOptimize(r);
    }
  }
  state.SetItemsProcessed(state.iterations() * frames.size());
  state.counters["per_image_us"] = benchmark::Counter(
      frames.size() / 1e6, benchmark::Counter::kIsIterationInvariantRate |
                               benchmark::Counter::kInvert);
}

void BM_ManhattanCalibrated(benchmark::State& state) {
  ManhattanOptions o;  // York Urban's calibration
  o.fx = o.fy = 674.918;
  o.cx = 306.551;
  o.cy = 250.454;
  RunManhattan(state, o);
}
BENCHMARK(BM_ManhattanCalibrated)->Unit(benchmark::kMillisecond);

void BM_ManhattanUnknownFocal(benchmark::State& state) {
  RunManhattan(state, ManhattanOptions{});
}
BENCHMARK(BM_ManhattanUnknownFocal)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lineseg

BENCHMARK_MAIN();
