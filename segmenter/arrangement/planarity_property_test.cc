// Property test of stage 6 (issue 16): on random and degenerate line sets
// (line_sets_for_test.h) every partition -- the full arrangement and the kinetic one with
// K = 1 and 2 -- builds, gets its faces and passes the whole validator, planarity included,
// and its bounded faces' areas sum to the image area.
//
// ctest runs LINESEG_PLANARITY_SETS sets (default 300); the measured one-off of
// segmenter/arrangement/README.md runs 100000:
//   LINESEG_PLANARITY_SETS=100000 LINESEG_PLANARITY_THOUSANDS=0 \
//     build/release/segmenter/test_segmenter_arrangement_planarity

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "segmenter/arrangement/arrangement.h"
#include "segmenter/arrangement/line_sets_for_test.h"
#include "segmenter/arrangement/validate.h"
#include "segmenter/polygons/polygons.h"

namespace lineseg {
namespace {

using test_sets::Kind;
using test_sets::LineSet;

// Builds one partition of the set; "" when it validates and its areas sum, else why not.
std::string CheckPartition(const LineSet& set, const ArrangementOptions& options) {
  Arrangement a = BuildArrangement(set.segments, set.width, set.height, options);
  const std::vector<ConvexPolygon> faces = BuildFaces(&a);
  std::string error;
  ValidateOptions v;  // every check, planarity included (the default)
  v.convexity_tolerance_px = 2.0 * options.snap_distance_px;  // as the pipeline
  if (!Validate(a, &error, v)) return error;
  double sum = 0.0;
  for (const ConvexPolygon& f : faces) sum += f.area;
  const double image_area = static_cast<double>(set.width) * set.height;
  if (std::abs(sum - image_area) > 1e-9 * image_area) {
    return "face areas sum to " + std::to_string(sum) + ", not " + std::to_string(image_area);
  }
  return "";
}

TEST(Planarity, ThousandsOfSegmentsValidate) {
  // One set of 1000-3000 random segments in 640 x 480 (past 1500 the full arrangement falls
  // back to the kinetic partition with K = 2).
  const LineSet set = test_sets::MakeSet(Kind::kThousands, 0);
  ASSERT_GE(set.segments.size(), 1000u);
  ArrangementOptions full, kinetic;
  kinetic.partition = PartitionKind::kKinetic;
  EXPECT_EQ(CheckPartition(set, full), "") << set.segments.size() << " segments, full";
  EXPECT_EQ(CheckPartition(set, kinetic), "") << set.segments.size() << " segments, kinetic";
}

TEST(Planarity, EveryPartitionOfRandomAndDegenerateSetsValidates) {
  const int count = test_sets::SetCount("LINESEG_PLANARITY_SETS", 300);
  ArrangementOptions full, kinetic1, kinetic2;
  kinetic1.partition = kinetic2.partition = PartitionKind::kKinetic;
  kinetic1.kinetic_hits = 1;
  kinetic2.kinetic_hits = 2;
  const struct {
    const char* name;
    const ArrangementOptions* options;
  } partitions[] = {{"full", &full}, {"kinetic K=1", &kinetic1}, {"kinetic K=2", &kinetic2}};
  int failures = 0;
  int64_t segments = 0;
  std::vector<int> per_kind(static_cast<int>(Kind::kNumKinds), 0);
  // LINESEG_PLANARITY_THOUSANDS=0 leaves out the sets of thousands of segments (seconds
  // each; ThousandsOfSegmentsValidate runs one), for the 100000-set measured run.
  const char* thousands_env = std::getenv("LINESEG_PLANARITY_THOUSANDS");
  const bool thousands = thousands_env == nullptr || std::string(thousands_env) != "0";
  for (int i = 0; i < count; ++i) {
    const Kind kind = test_sets::KindOf(i);
    if (kind == Kind::kThousands && !thousands) continue;
    const LineSet set = test_sets::MakeSet(kind, i);
    ++per_kind[static_cast<int>(kind)];
    segments += static_cast<int64_t>(set.segments.size());
    for (const auto& p : partitions) {
      const std::string why = CheckPartition(set, *p.options);
      if (why.empty()) continue;
      if (++failures <= 10) {
        ADD_FAILURE() << set.name << " (" << set.width << "x" << set.height << ", "
                      << set.segments.size() << " segments), " << p.name << ": " << why;
      }
    }
  }
  std::printf("planarity: %d sets (", count);
  for (int k = 0; k < static_cast<int>(Kind::kNumKinds); ++k) {
    std::printf("%s%s %d", k ? ", " : "", test_sets::KindName(static_cast<Kind>(k)), per_kind[k]);
  }
  std::printf("), %lld segments, 3 partitions each: %d failed\n",
              static_cast<long long>(segments), failures);
  EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace lineseg
