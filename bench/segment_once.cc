// SegmentImage on one photo, for instruction counts under valgrind (`lineseg` itself does
// not run under valgrind 3.19: it stops on the rdtscp of libhwy's initialiser, loaded
// through OpenImageIO; this program reads the photo with cv::imread only). One thread.
//
//   valgrind --tool=callgrind --toggle-collect="lineseg::SegmentImage*"
//     build/release/bench/segment_once PHOTO [--method lineseg|paper] [--size WxH]
//     [--runs N] [--set section.option=value ...]
//
// Prints the number of lines and regions of the last run (so that two builds can be checked
// to give the same result before their counts are compared).
#include <cstdio>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "segmenter/pipeline/options_io.h"
#include "segmenter/pipeline/pipeline.h"
#include "segmenter/pipeline/presets.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: segment_once PHOTO [--method lineseg|paper] [--size WxH] [--runs N] "
                 "[--set key=value ...]\n");
    return 2;
  }
  std::string method = "lineseg";
  int width = 0, height = 0, runs = 1;
  lineseg::PaperSegmenterOptions options = lineseg::ImprovedSegmenterOptions();
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--method") {
      method = value;
      if (method == "paper") options = lineseg::PaperSegmenterOptions();
    } else if (flag == "--size") {
      if (std::sscanf(value.c_str(), "%dx%d", &width, &height) != 2) return 2;
    } else if (flag == "--runs") {
      runs = std::atoi(value.c_str());
    } else if (flag == "--set") {
      lineseg::ApplyOptionAssignment(value, &options);
    } else {
      std::fprintf(stderr, "segment_once: unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  cv::setNumThreads(1);
  cv::Mat image = cv::imread(argv[1], cv::IMREAD_COLOR);
  if (image.empty()) {
    std::fprintf(stderr, "segment_once: cannot read %s\n", argv[1]);
    return 1;
  }
  if (width > 0 && height > 0) {
    cv::Mat resized;
    cv::resize(image, resized, cv::Size(width, height), 0, 0, cv::INTER_AREA);
    image = resized;
  }
  lineseg::Segmentation s;
  for (int r = 0; r < runs; ++r) s = lineseg::SegmentImage(image, options);
  std::printf("%s %s: %zu lines, %zu regions, %.2f ms\n", argv[1], method.c_str(), s.lines.size(),
              s.regions.size(), s.timing_ms.total);
  return 0;
}
