// Google Benchmark of the paper's pipeline, per stage, single thread (cv::setNumThreads(1)),
// at the paper's 384x288: cv::Canny alone as the reference measured in the same run, then
// preprocess, the line detector (stages 2-5), and each polygon stage on the previous stage's
// output: arrangement (6), faces + validation (7), homogeneity (8), merge + objects (9-10),
// and the whole SegmentImage. Frames: the York Urban training photos resized to 384x288
// when LINESEG_YORK_DIR holds them (skipped otherwise), and a drawn wall-door-floor scene.
//
//   build/release/bench/segment_bench [--benchmark_filter=York]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "core/file_io.h"
#include "core/image_io.h"
#include "segmenter/pipeline/pipeline.h"

namespace lineseg {
namespace {

constexpr int kWidth = 384, kHeight = 288;  // the paper's frame size

// One frame with every stage's input precomputed.
struct Frame {
  cv::Mat bgr;
  PreprocessedImage pre;
  std::vector<LineSegment> lines;
  Arrangement arrangement;  // with faces
  std::vector<ConvexPolygon> faces;
  HomogeneityResult homogeneity;
  MergeResult merge;
};

const PaperSegmenterOptions& Options() {
  static const PaperSegmenterOptions options;
  return options;
}

Frame MakeFrame(const cv::Mat& any) {
  Frame f;
  cv::resize(ToBgr8(any), f.bgr, cv::Size(kWidth, kHeight), 0, 0, cv::INTER_AREA);
  const PaperSegmenterOptions& o = Options();
  f.pre = Preprocess(f.bgr, o.lines.preprocess);
  f.lines = DetectPaperLines(f.pre.grey, o.lines).segments;
  f.arrangement = BuildArrangement(f.lines, kWidth, kHeight, o.polygons.arrangement);
  f.faces = BuildFaces(&f.arrangement);
  f.homogeneity = TestHomogeneity(f.arrangement, f.faces, f.pre.yuv, o.polygons.homogeneity);
  f.merge = MergeFaces(f.arrangement, f.homogeneity.stats, o.polygons.merge);
  return f;
}

// A wall with a door and a window, a darker floor band, sensor noise (seeded).
std::vector<Frame> DrawnFrames() {
  cv::Mat bgr(kHeight, kWidth, CV_8UC3, cv::Scalar(175, 185, 195));
  cv::rectangle(bgr, cv::Point(0, 230), cv::Point(383, 287), cv::Scalar(70, 80, 95), cv::FILLED);
  cv::rectangle(bgr, cv::Point(140, 70), cv::Point(219, 229), cv::Scalar(40, 60, 120), cv::FILLED);
  cv::rectangle(bgr, cv::Point(260, 60), cv::Point(349, 139), cv::Scalar(235, 225, 210),
                cv::FILLED);
  cv::Mat noise(kHeight, kWidth, CV_16SC3);
  cv::RNG rng(3);
  rng.fill(noise, cv::RNG::NORMAL, 0, 2.0);
  cv::Mat noisy;
  cv::add(bgr, noise, noisy, cv::noArray(), CV_8UC3);
  return {MakeFrame(noisy)};
}

std::vector<Frame> YorkFrames() {
  std::vector<Frame> frames;
  const std::filesystem::path dir = LINESEG_YORK_DIR;
  std::vector<std::filesystem::path> files = ListFilesWithExtension(dir, ".jpg");
  constexpr size_t kMaxFrames = 12;  // enough variety; keeps the set-up short
  if (files.size() > kMaxFrames) files.resize(kMaxFrames);
  for (const auto& file : files) frames.push_back(MakeFrame(ReadImage(file)));
  return frames;
}

template <typename Body>
void RunOverFrames(benchmark::State& state, const std::vector<Frame>& frames, Body body) {
  size_t i = 0;
  for (auto _ : state) {
    body(frames[i]);
    i = (i + 1) % frames.size();
  }
  double lines = 0, faces = 0;
  for (const Frame& f : frames) lines += f.lines.size(), faces += f.faces.size();
  state.counters["frames"] = static_cast<double>(frames.size());
  state.counters["lines"] = lines / frames.size();
  state.counters["faces"] = faces / frames.size();
}

void Register(const std::string& set, const std::vector<Frame>* frames) {
  if (frames->empty()) return;
  const PaperSegmenterOptions& o = Options();
  auto add = [&](const std::string& name, auto body) {
    benchmark::RegisterBenchmark((name + "/" + set).c_str(),
                                 [frames, body](benchmark::State& state) {
                                   RunOverFrames(state, *frames, body);
                                 })
        ->Unit(benchmark::kMillisecond);
  };
  add("0_Canny_reference", [&o](const Frame& f) {
    cv::Mat edges;
    cv::Canny(f.pre.grey, edges, o.lines.edges.low_threshold, o.lines.edges.high_threshold, 3,
              o.lines.edges.l2_gradient);
    benchmark::DoNotOptimize(edges.data);
  });
  add("1_Preprocess", [&o](const Frame& f) {
    benchmark::DoNotOptimize(Preprocess(f.bgr, o.lines.preprocess).yuv.data);
  });
  add("2to5_Lines", [&o](const Frame& f) {
    benchmark::DoNotOptimize(DetectPaperLines(f.pre.grey, o.lines).segments.size());
  });
  add("6_Arrangement", [&o](const Frame& f) {
    Arrangement a = BuildArrangement(f.lines, kWidth, kHeight, o.polygons.arrangement);
    benchmark::DoNotOptimize(a.NumEdges());
  });
  add("7_FacesAndValidate", [](const Frame& f) {
    Arrangement a = f.arrangement;
    std::vector<ConvexPolygon> faces = BuildFaces(&a);
    std::string error;
    benchmark::DoNotOptimize(Validate(a, &error));
    benchmark::DoNotOptimize(faces.size());
  });
  add("8_Homogeneity", [&o](const Frame& f) {
    benchmark::DoNotOptimize(
        TestHomogeneity(f.arrangement, f.faces, f.pre.yuv, o.polygons.homogeneity).num_kept);
  });
  add("9to10_MergeAndObjects", [&o](const Frame& f) {
    const MergeResult m = MergeFaces(f.arrangement, f.homogeneity.stats, o.polygons.merge);
    benchmark::DoNotOptimize(
        BuildObjects(f.arrangement, f.faces, f.homogeneity.stats, m, o.polygons.objects).size());
  });
  add("All_SegmentImage", [&o](const Frame& f) {
    benchmark::DoNotOptimize(SegmentImage(f.bgr, o).regions.size());
  });
}

}  // namespace
}  // namespace lineseg

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  benchmark::Initialize(&argc, argv);
  static const std::vector<lineseg::Frame> drawn = lineseg::DrawnFrames();
  static const std::vector<lineseg::Frame> york = lineseg::YorkFrames();
  lineseg::Register("Drawn", &drawn);
  lineseg::Register("York384", &york);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
