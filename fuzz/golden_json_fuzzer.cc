// lineseg.golden/2 text -> the golden reader, then a check of the golden against itself.
#include "core/json_io.h"
#include "eval/golden/golden.h"
#include "fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lineseg;
  fuzz::ExpectingOnlyErrors([&] {
    const Json j = ParseJson(fuzz::Text(data, size), "golden.json");
    const eval::Golden g = eval::GoldenFromJson(j, "golden.json", /*read_v1=*/size % 2 == 0);
    eval::FormatGoldenCheck(g, eval::CheckGolden(g, g, eval::GoldenTolerance{}));
  });
  return 0;
}
