// Bytes -> a small image (width, height, channels, depth from the first bytes, then pixels)
// -> one method of the registry, chosen by a byte. Checks what the CLI writes: a size equal
// to the input's and regions whose areas do not exceed the image.
#include <opencv2/core.hpp>

#include "baselines/registry/registry.h"
#include "core/geometry.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lineseg;
  if (size < 5) return 0;
  static const char* kMethods[] = {"lineseg",  "paper",       "issa",         "felzenszwalb",
                                   "meanshift", "lines:lsd",  "lines:edlines", "lines:fld",
                                   "lines:houghp"};
  const int width = 1 + data[0] % 64, height = 1 + data[1] % 64;
  const int channels = (data[2] % 3 == 0) ? 1 : (data[2] % 3 == 1 ? 3 : 4);
  const bool wide = data[3] & 1;
  const char* method = kMethods[data[4] % (sizeof(kMethods) / sizeof(kMethods[0]))];
  data += 5;
  size -= 5;
  cv::Mat image(height, width, CV_MAKETYPE(wide ? CV_16U : CV_8U, channels));
  const size_t bytes = image.total() * image.elemSize();
  for (size_t i = 0; i < bytes; ++i) image.data[i] = size ? data[i % size] : 0;
  fuzz::ExpectingOnlyErrors([&] {
    const Segmentation s = SegmentImageWithMethod(image, MethodOptionsFor(method));
    if (s.width != width || s.height != height) __builtin_trap();
    double area = 0;
    for (const Region& r : s.regions) area += Area(r.polygons);
    if (area > width * static_cast<double>(height) * (1 + 1e-6) + 1e-6) __builtin_trap();
  });
  return 0;
}
