#include "eval/metrics/semantic_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace lineseg {
namespace {

constexpr double kAreaTolerance = 1e-3;  // px^2; Clipper rounds to 1/1024 px
constexpr int kFloor = 0, kCeiling = 1, kWall = 2, kDoor = 3, kOther = 4, kNone = 5;

MultiPolygon Rect(double x0, double y0, double x1, double y1) {
  return {Polygon{{Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)}, {}}};
}

Region Labelled(int id, MultiPolygon polygons, RegionClass c) {
  Region r;
  r.id = id;
  r.polygons = std::move(polygons);
  r.label = RegionLabel{c, 1.0};
  return r;
}

// A 100 x 100 frame: wall on top (rows 0..60), floor below, a 20 x 50 door in the wall.
std::vector<GroundTruthObject> Frame() {
  return {{1, "wall", Rect(0, 0, 100, 60)},
          {2, "floor", Rect(0, 60, 100, 100)},
          {3, "door", Rect(40, 10, 60, 60)}};
}

TEST(ScoreSemantics, PerfectLabelsGiveIouOneAndADiagonalConfusion) {
  // The wall object overlaps the door here (a wall with the door painted on it): the
  // predicted wall is the wall outline too, so both agree exactly.
  const std::vector<Region> pred{Labelled(0, Rect(0, 0, 100, 60), RegionClass::kWall),
                                 Labelled(1, Rect(0, 60, 100, 100), RegionClass::kFloor),
                                 Labelled(2, Rect(40, 10, 60, 60), RegionClass::kDoor)};
  const SemanticScores s = ScoreSemantics(Frame(), pred, SemanticMetricOptions());
  EXPECT_NEAR(s.Iou(kFloor), 1.0, 1e-9);
  EXPECT_NEAR(s.Iou(kWall), 1.0, 1e-9);
  EXPECT_NEAR(s.Iou(kDoor), 1.0, 1e-9);
  EXPECT_TRUE(std::isnan(s.Iou(kCeiling)));  // no ceiling in truth or prediction
  EXPECT_NEAR(s.confusion[kFloor][kFloor], 4000.0, kAreaTolerance);
  EXPECT_NEAR(s.confusion[kFloor][kWall], 0.0, kAreaTolerance);
  EXPECT_NEAR(s.confusion[kDoor][kWall], 1000.0, kAreaTolerance);  // the overlap above
  EXPECT_EQ(s.door_tp, 1);
  EXPECT_EQ(s.door_fp, 0);
  EXPECT_EQ(s.door_fn, 0);
  EXPECT_DOUBLE_EQ(s.DoorF1(), 1.0);
}

TEST(ScoreSemantics, AFloorLeakingIntoTheWallCostsBothClasses) {
  // The predicted floor reaches 20 rows up into the wall (rows 40..100).
  const std::vector<GroundTruthObject> gt{{1, "wall", Rect(0, 0, 100, 60)},
                                          {2, "floor", Rect(0, 60, 100, 100)}};
  const std::vector<Region> pred{Labelled(0, Rect(0, 0, 100, 40), RegionClass::kWall),
                                 Labelled(1, Rect(0, 40, 100, 100), RegionClass::kFloor)};
  const SemanticScores s = ScoreSemantics(gt, pred, SemanticMetricOptions());
  // Floor: I = 4000, U = 4000 + 6000 - 4000 = 6000. Wall: I = 4000, U = 6000 + 4000 - 4000.
  EXPECT_NEAR(s.Iou(kFloor), 4000.0 / 6000.0, 1e-6);
  EXPECT_NEAR(s.Iou(kWall), 4000.0 / 6000.0, 1e-6);
  EXPECT_NEAR(s.confusion[kWall][kFloor], 2000.0, kAreaTolerance);
  EXPECT_NEAR(s.confusion[kWall][kNone], 0.0, kAreaTolerance);
}

TEST(ScoreSemantics, UnlabelledRegionsAndUncoveredPixelsAreNone) {
  Region unlabelled;
  unlabelled.id = 0;
  unlabelled.polygons = Rect(0, 0, 50, 60);  // half the wall, no class
  const std::vector<Region> pred{unlabelled,
                                 Labelled(1, Rect(50, 0, 100, 30), RegionClass::kWall)};
  const SemanticScores s = ScoreSemantics({{1, "wall", Rect(0, 0, 100, 60)}}, pred,
                                          SemanticMetricOptions());
  EXPECT_NEAR(s.confusion[kWall][kWall], 1500.0, kAreaTolerance);
  EXPECT_NEAR(s.confusion[kWall][kNone], 4500.0, kAreaTolerance);
  EXPECT_NEAR(s.Iou(kWall), 1500.0 / 6000.0, 1e-6);
}

TEST(ScoreSemantics, DoorsMatchOneToOneAtHalfIou) {
  const std::vector<GroundTruthObject> gt{{1, "door", Rect(0, 0, 20, 50)},
                                          {2, "door", Rect(50, 0, 70, 50)},
                                          {3, "door", Rect(80, 0, 81, 10)}};  // 10 px^2: small
  // Region 0 covers door 1 exactly; region 1 covers 40% of door 2 (IoU 0.4: no match);
  // region 2 lies on the small door (not required, not a false positive); region 3 is a
  // second copy of door 1 (one-to-one: a false positive).
  const std::vector<Region> pred{Labelled(0, Rect(0, 0, 20, 50), RegionClass::kDoor),
                                 Labelled(1, Rect(50, 0, 70, 20), RegionClass::kDoor),
                                 Labelled(2, Rect(80, 0, 81, 10), RegionClass::kDoor),
                                 Labelled(3, Rect(0, 0, 20, 50), RegionClass::kDoor)};
  const SemanticScores s = ScoreSemantics(gt, pred, SemanticMetricOptions());
  EXPECT_EQ(s.door_tp, 1);
  EXPECT_EQ(s.door_fp, 2);
  EXPECT_EQ(s.door_fn, 1);
  EXPECT_DOUBLE_EQ(s.DoorPrecision(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.DoorRecall(), 0.5);
  EXPECT_DOUBLE_EQ(s.DoorF1(), 2.0 / 5.0);

  SemanticMetricOptions loose;
  loose.door_match_iou = 0.4;
  EXPECT_EQ(ScoreSemantics(gt, pred, loose).door_tp, 2);
}

TEST(ScoreSemantics, FramesAddUp) {
  const std::vector<Region> pred{Labelled(0, Rect(0, 0, 100, 100), RegionClass::kWall)};
  SemanticScores a = ScoreSemantics({{1, "wall", Rect(0, 0, 100, 50)}}, pred, {});
  const SemanticScores b = ScoreSemantics({{1, "wall", Rect(0, 0, 100, 100)}}, pred, {});
  EXPECT_NEAR(a.Iou(kWall), 0.5, 1e-6);
  EXPECT_NEAR(b.Iou(kWall), 1.0, 1e-6);
  a.Add(b);
  // Summed: I = 5000 + 10000, U = 10000 + 10000, not the mean of the two ratios.
  EXPECT_NEAR(a.Iou(kWall), 15000.0 / 20000.0, 1e-6);
}

TEST(ScoreSemantics, RejectsUnknownClassesAndBadOptions) {
  EXPECT_THROW(ScoreSemantics({{1, "sofa", Rect(0, 0, 1, 1)}}, {}, {}), Error);
  SemanticMetricOptions bad;
  bad.door_match_iou = 0.0;
  EXPECT_THROW(ScoreSemantics({}, {}, bad), Error);
  EXPECT_EQ(kOther, SemanticClassIndex("other"));
  EXPECT_EQ(-1, SemanticClassIndex("none"));
}

}  // namespace
}  // namespace lineseg
