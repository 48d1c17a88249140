// A program of a lineseg user: segments one image with the installed library.
//   consumer IMAGE      (any image cv::imread reads)
#include <lineseg/lineseg.h>

#include <cstdio>
#include <opencv2/imgcodecs.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer IMAGE\n");
    return 2;
  }
  const cv::Mat image = cv::imread(argv[1], cv::IMREAD_COLOR);
  if (image.empty()) {
    std::fprintf(stderr, "consumer: cannot read %s\n", argv[1]);
    return 1;
  }
  try {
    lineseg::Segmentation s = lineseg::SegmentImage(image, lineseg::SegmenterOptions{});
    std::printf("%s: %dx%d, %zu lines, %zu regions, %.1f ms (lineseg %s)\n", argv[1], s.width,
                s.height, s.lines.size(), s.regions.size(), s.timing_ms.total, lineseg::kVersion);
    for (const lineseg::Region& r : s.regions) {
      if (r.area < 0.05 * s.width * s.height) continue;
      std::printf("  region %d: %.0f px^2, mean Y %.0f\n", r.id, r.area, r.mean_yuv[0]);
    }
  } catch (const lineseg::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
  return 0;
}
