// Bytes -> a line set in a small image -> BuildArrangement + BuildFaces with crossings split,
// then the full validator (planarity included) as the oracle: a violation is a finding.
// Coordinates come in 16-bit steps of 1/64 px over [-64, 960) px around the image, so that
// near-parallel, concurrent and border-hugging lines are all reachable.
#include <cstdio>
#include <cstdlib>

#include "fuzz/fuzz_common.h"
#include "segmenter/arrangement/arrangement.h"
#include "segmenter/arrangement/validate.h"
#include "segmenter/polygons/polygons.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lineseg;
  if (size < 2) return 0;
  const int width = 1 + data[0] % 128 * 4, height = 1 + data[1] % 128 * 4;
  data += 2;
  size -= 2;
  auto coordinate = [&](size_t i) {
    return (data[i] | (data[i + 1] << 8)) / 64.0 - 64.0;
  };
  std::vector<LineSegment> segments;
  for (size_t i = 0; i + 8 <= size && segments.size() < 96; i += 8) {
    segments.push_back({Vec2(coordinate(i), coordinate(i + 2)),
                        Vec2(coordinate(i + 4), coordinate(i + 6))});
  }
  fuzz::ExpectingOnlyErrors([&] {
    ArrangementOptions options;
    options.split_crossings = true;
    Arrangement arrangement = BuildArrangement(segments, width, height, options);
    BuildFaces(&arrangement);
    ValidateOptions check;
    check.check_planarity = true;
    std::string error;
    if (!Validate(arrangement, &error, check)) {
      std::fprintf(stderr, "arrangement fuzzer: %dx%d, %zu segments: %s\n", width, height,
                   segments.size(), error.c_str());
      std::abort();
    }
  });
  return 0;
}
