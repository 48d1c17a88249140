// --set strings, one per line: the first line names the method, the others are applied as
// `lineseg segment --set` (method options) or `lineseg render --set` (scene fields) would.
#include <sstream>

#include "baselines/registry/registry.h"
#include "core/json_io.h"
#include "fuzz/fuzz_common.h"
#include "scenegen/scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lineseg;
  std::istringstream lines(fuzz::Text(data, size));
  std::string method;
  std::getline(lines, method);
  std::vector<std::string> assignments;
  for (std::string a; std::getline(lines, a);) assignments.push_back(a);
  fuzz::ExpectingOnlyErrors([&] {
    MethodOptions options = MethodOptionsFor(method.empty() ? "paper" : method);
    for (const std::string& a : assignments) ApplyMethodOptionAssignment(a, &options);
    std::string error;
    if (options.Check(&error)) MethodOptionsToJson(options);
  });
  fuzz::ExpectingOnlyErrors([&] {
    Json scene = scenegen::NormalizeSceneJson(Json::object(), "fuzz");
    for (const std::string& a : assignments) scenegen::ApplyOverride(&scene, a);
    scenegen::SceneFromJson(scene, "fuzz", "fuzz");
  });
  return 0;
}
