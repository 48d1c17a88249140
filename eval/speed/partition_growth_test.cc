#include "eval/speed/partition_growth.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lineseg {
namespace {

TEST(PartitionGrowth, LogLogSlopeOfAPowerLaw) {
  std::vector<double> x, y;
  for (double v : {10.0, 100.0, 1000.0}) {
    x.push_back(v);
    y.push_back(3.0 * v * v);
  }
  EXPECT_NEAR(LogLogSlope(x, y), 2.0, 1e-12);
  y = {0.0, 5.0, 50.0};  // the zero (not measured) is left out: slope of the other two
  EXPECT_NEAR(LogLogSlope(x, y), 1.0, 1e-12);
}

TEST(PartitionGrowth, KineticFacesGrowLinearlyFullOnesQuadratically) {
  // Faces, not times (timing never decides a test): from 100 to 400 segments the full
  // arrangement's faces grow ~16x (n^2), the kinetic partition's (K = 2) ~4x (n).
  const GrowthResult r = MeasurePartitionGrowth({100, 400}, 640, 480, 2, 1, 400);
  ASSERT_EQ(r.points.size(), 2u);
  const double full = static_cast<double>(r.points[1].full_faces) / r.points[0].full_faces;
  const double kinetic =
      static_cast<double>(r.points[1].kinetic_faces) / r.points[0].kinetic_faces;
  EXPECT_GT(full, 10.0);
  EXPECT_LT(kinetic, 6.0);
  EXPECT_GT(kinetic, 2.5);
  // Random segments are seeded: the same sets twice.
  EXPECT_EQ(RandomGrowthSegments(50, 640, 480, 3)[7].p0,
            RandomGrowthSegments(50, 640, 480, 3)[7].p0);
}

}  // namespace
}  // namespace lineseg
