// Scene file text -> parser, normalizer, validator, world and analytic ground truth (no GL).
#include "core/json_io.h"
#include "fuzz/fuzz_common.h"
#include "scenegen/groundtruth/groundtruth.h"
#include "scenegen/scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lineseg;
  fuzz::ExpectingOnlyErrors([&] {
    const Json raw = ParseJson(fuzz::Text(data, size), "fuzz.json");
    const scenegen::Scene scene = scenegen::SceneFromJson(raw, "fuzz", "fuzz.json");
    const scenegen::World world = scenegen::BuildWorld(scene);
    scenegen::ComputeGroundTruth(world, scenegen::MakeCamera(scene));
  });
  return 0;
}
