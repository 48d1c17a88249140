// Bytes -> a line set in a small image (segmenter/arrangement/line_bytes.h) -> BuildArrangement
// + BuildFaces, the full arrangement and (top bit of byte 0) the kinetic partition, then the
// full validator (planarity included) as the oracle: a violation is a finding.
#include <cstdio>
#include <cstdlib>

#include "fuzz/fuzz_common.h"
#include "segmenter/arrangement/arrangement.h"
#include "segmenter/arrangement/line_bytes.h"
#include "segmenter/arrangement/validate.h"
#include "segmenter/polygons/polygons.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace lineseg;
  LineBytes set;
  if (!DecodeLineBytes(data, size, &set)) return 0;
  fuzz::ExpectingOnlyErrors([&] {
    for (const bool kinetic : {false, true}) {
      if (kinetic && !set.kinetic) continue;
      ArrangementOptions options;
      if (kinetic) {
        options.partition = PartitionKind::kKinetic;
        options.kinetic_hits = set.kinetic_hits;
      }
      Arrangement arrangement = BuildArrangement(set.segments, set.width, set.height, options);
      BuildFaces(&arrangement);
      std::string error;
      if (!Validate(arrangement, &error)) {  // every check, planarity included
        std::fprintf(stderr, "arrangement fuzzer: %dx%d, %zu segments, %s: %s\n", set.width,
                     set.height, set.segments.size(), kinetic ? "kinetic" : "full",
                     error.c_str());
        std::abort();
      }
    }
  });
  return 0;
}
