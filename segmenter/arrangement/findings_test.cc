// The arrangement fuzzer's findings (fuzz/regressions/arrangement/, issue 16) as regression
// tests: before stage 6 snap rounded its edges, each failed the validator -- two edges meeting
// without a shared vertex near a corner (crash-3b0c..., crash-db33..., with the old
// split_crossings on) and a face bent 1.29 px past convexity at a knot vertex
// (crash-27f0...). Each must now validate as the full arrangement and as the kinetic
// partition with K = 1 and 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "segmenter/arrangement/arrangement.h"
#include "segmenter/arrangement/line_bytes.h"
#include "segmenter/arrangement/line_sets_for_test.h"
#include "segmenter/arrangement/validate.h"
#include "segmenter/polygons/polygons.h"

namespace lineseg {
namespace {

namespace fs = std::filesystem;

// The full arrangement for hits = 0, else the kinetic partition with K = hits.
ArrangementOptions PartitionOptions(int hits) {
  ArrangementOptions options;
  if (hits > 0) {
    options.partition = PartitionKind::kKinetic;
    options.kinetic_hits = hits;
  }
  return options;
}

TEST(FuzzFindings, EveryArrangementFindingValidates) {
  const fs::path dir = fs::path(LINESEG_SOURCE_DIR) / "fuzz" / "regressions" / "arrangement";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
    LineBytes set;
    ASSERT_TRUE(DecodeLineBytes(bytes.data(), bytes.size(), &set)) << entry.path();
    ++files;
    for (const int hits : {0, 1, 2}) {  // 0: the full arrangement
      const ArrangementOptions options = PartitionOptions(hits);
      Arrangement a = BuildArrangement(set.segments, set.width, set.height, options);
      BuildFaces(&a);
      std::string error;
      EXPECT_TRUE(Validate(a, &error)) << entry.path().filename() << " (" << set.width << "x"
                                       << set.height << ", " << set.segments.size()
                                       << " segments), K = " << hits << ": " << error;
    }
  }
  EXPECT_EQ(files, 4);
}

// Two sets of the 100000-set planarity run (planarity_property_test.cc): lines through the
// pixel centres of a 7 x 5 image, where a crossing 0.5 px (= snap_distance_px) inside the top
// border was put on the border's own vertex list by step 4's walk, so the outer face ran
// through (2, 0) and had area -34.81 (-34.31 .. -34.67 for K = 1, 2), not -35. The validator
// checks the outer face's area against -W H, and the bounded faces must sum to W H.
TEST(FuzzFindings, CrossingsHalfAPixelInsideTheBorderStayOffIt) {
  for (const int index : {45034, 96574}) {
    const test_sets::LineSet set = test_sets::MakeSet(test_sets::Kind::kPixelCentres, index);
    ASSERT_EQ(set.width * set.height, 35) << set.name;
    for (const int hits : {0, 1, 2}) {  // 0: the full arrangement
      const ArrangementOptions options = PartitionOptions(hits);
      Arrangement a = BuildArrangement(set.segments, set.width, set.height, options);
      const std::vector<ConvexPolygon> faces = BuildFaces(&a);
      ValidateOptions v;
      v.convexity_tolerance_px = 2.0 * options.snap_distance_px;  // as the pipeline
      std::string error;
      EXPECT_TRUE(Validate(a, &error, v)) << set.name << ", K = " << hits << ": " << error;
      double sum = 0.0;
      for (const ConvexPolygon& f : faces) sum += f.area;
      EXPECT_NEAR(sum, 35.0, 1e-9) << set.name << ", K = " << hits;
    }
  }
}

}  // namespace
}  // namespace lineseg
