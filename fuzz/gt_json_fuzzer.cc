// lineseg.gt/1 text -> the ground-truth reader.
#include "core/json_io.h"
#include "fuzz/fuzz_common.h"
#include "scenegen/groundtruth/gt_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lineseg;
  fuzz::ExpectingOnlyErrors([&] {
    const Json j = ParseJson(fuzz::Text(data, size), "gt.json");
    RequireSchema(j, scenegen::kGroundTruthSchema, "gt.json");
    scenegen::GroundTruthFromJson(j, "gt.json");
  });
  return 0;
}
