// lineseg.segmentation/1 text -> the segmentation reader (lineseg eval frame's input).
#include "core/json_io.h"
#include "fuzz/fuzz_common.h"
#include "segmenter/pipeline/segmentation_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lineseg;
  fuzz::ExpectingOnlyErrors([&] {
    const Json j = ParseJson(fuzz::Text(data, size), "seg.json");
    RequireSchema(j, kSegmentationSchema, "seg.json");
    SegmentationFromJson(j, "seg.json");
  });
  return 0;
}
