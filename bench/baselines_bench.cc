// Google Benchmark of the baselines (issue 4), single thread: the ISSA-style line source
// (Canny + orientation-selective Hough + supported extents), with its Canny alone as the
// reference in the same run, and the two pixel-based region segmenters (labels + exact
// outlines). Frames: the York Urban training photos resized to the paper's 384x288 when
// LINESEG_YORK_DIR holds them, and a drawn corridor frame always.
//
//   build/release/bench/baselines_bench [--benchmark_filter=Issa]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "baselines/issa/issa_lines.h"
#include "baselines/pixel_segmenters/felzenszwalb.h"
#include "baselines/pixel_segmenters/label_regions.h"
#include "baselines/pixel_segmenters/meanshift.h"
#include "core/file_io.h"
#include "core/image_io.h"

namespace lineseg {
namespace {

constexpr int kWidth = 384, kHeight = 288;  // the paper's frame size

struct Frame {
  cv::Mat bgr, grey, yuv;
};

Frame MakeFrame(const cv::Mat& bgr_any) {
  Frame f;
  cv::resize(bgr_any, f.bgr, cv::Size(kWidth, kHeight), 0, 0, cv::INTER_AREA);
  cv::cvtColor(f.bgr, f.grey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(f.bgr, f.yuv, cv::COLOR_BGR2YUV);
  return f;
}

// A corridor-like drawing: walls, a floor trapezoid towards a vanishing point, two doors.
std::vector<Frame> DrawnFrames() {
  cv::Mat bgr(kHeight, kWidth, CV_8UC3, cv::Scalar(180, 190, 200));
  const std::vector<cv::Point> floor = {{0, 287}, {150, 160}, {234, 160}, {383, 287}};
  cv::fillPoly(bgr, std::vector<std::vector<cv::Point>>{floor}, cv::Scalar(60, 70, 90));
  cv::rectangle(bgr, cv::Point(60, 60), cv::Point(90, 220), cv::Scalar(40, 60, 120), cv::FILLED);
  cv::rectangle(bgr, cv::Point(290, 70), cv::Point(320, 210), cv::Scalar(40, 60, 120), cv::FILLED);
  return {MakeFrame(bgr)};
}

std::vector<Frame> YorkFrames() {
  std::vector<Frame> frames;
  const std::filesystem::path dir = LINESEG_YORK_DIR;
  for (const auto& file : ListFilesWithExtension(dir, ".jpg")) frames.push_back(MakeFrame(ToBgr8(ReadImage(file))));
  return frames;
}

template <typename Body>
void RunOverFrames(benchmark::State& state, const std::vector<Frame>& frames, Body body) {
  size_t i = 0;
  for (auto _ : state) {
    body(frames[i]);
    i = (i + 1) % frames.size();
  }
  state.counters["frames"] = static_cast<double>(frames.size());
}

void Register(const std::string& set, const std::vector<Frame>& frames) {
  if (frames.empty()) return;
  benchmark::RegisterBenchmark(("Canny/" + set).c_str(), [frames](benchmark::State& state) {
    const IssaLineOptions o;
    RunOverFrames(state, frames, [&](const Frame& f) {
      benchmark::DoNotOptimize(DetectEdges(f.grey, o.edges).data);
    });
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("IssaLines/" + set).c_str(), [frames](benchmark::State& state) {
    const IssaLineOptions o;
    double lines = 0;
    RunOverFrames(state, frames, [&](const Frame& f) {
      lines += static_cast<double>(DetectIssaLines(f.grey, o).size());
    });
    state.counters["lines"] = benchmark::Counter(lines, benchmark::Counter::kAvgIterations);
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("FelzenszwalbRegions/" + set).c_str(),
                               [frames](benchmark::State& state) {
    const FelzenszwalbOptions o;
    RunOverFrames(state, frames, [&](const Frame& f) {
      benchmark::DoNotOptimize(RegionsFromLabels(FelzenszwalbLabels(f.bgr, o), f.yuv));
    });
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("MeanShiftRegions/" + set).c_str(),
                               [frames](benchmark::State& state) {
    const MeanShiftOptions o;
    RunOverFrames(state, frames, [&](const Frame& f) {
      benchmark::DoNotOptimize(RegionsFromLabels(MeanShiftLabels(f.bgr, o), f.yuv));
    });
  })->Unit(benchmark::kMillisecond);
}

}  // namespace
}  // namespace lineseg

int main(int argc, char** argv) {
  cv::setNumThreads(1);  // single thread, as in the paper's comparison
  lineseg::Register("drawn_corridor", lineseg::DrawnFrames());
  lineseg::Register("york384x288", lineseg::YorkFrames());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
