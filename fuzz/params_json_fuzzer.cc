// --params text (JSON options of any method) -> the options reader and the checks.
#include "baselines/registry/registry.h"
#include "core/json_io.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lineseg;
  fuzz::ExpectingOnlyErrors([&] {
    MethodOptions options;
    ApplyMethodOptionsJson(ParseJson(fuzz::Text(data, size), "params.json"), "params.json",
                           &options);
    std::string error;
    if (options.Check(&error)) MethodOptionsToJson(options);
  });
  return 0;
}
