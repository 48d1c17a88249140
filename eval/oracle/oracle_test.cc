#include "eval/oracle/oracle.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace lineseg::eval {
namespace {

// Clipper rounds vertices to 1/1024 px; for shapes of ~100 px side the relative error of
// an area ratio stays below 1e-5.
constexpr double kTolerance = 1e-5;

MultiPolygon Rect(double x0, double y0, double x1, double y1) {
  return {Polygon{{Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)}, {}}};
}

// Wall [0,100]x[0,100] beside a door [100,150]x[0,100].
std::vector<GroundTruthObject> WallAndDoor() {
  return {{1, "wall", Rect(0, 0, 100, 100)}, {2, "door", Rect(100, 0, 150, 100)}};
}

RegionScores Oracle(const std::vector<GroundTruthObject>& objects,
                    const std::vector<MultiPolygon>& faces, const std::vector<bool>& use = {},
                    const RegionMetricOptions& options = {}) {
  const std::vector<int> owner = AssignFacesToObjects(objects, faces, options);
  return ScoreRegions(objects, OracleRegions(objects, faces, owner, use), options);
}

TEST(AssignFacesToObjects, FacesInsideObjectsGoToThem) {
  const std::vector<int> owner =
      AssignFacesToObjects(WallAndDoor(),
                           {Rect(0, 0, 60, 100), Rect(60, 0, 100, 100), Rect(100, 0, 150, 100),
                            Rect(200, 0, 220, 10)},
                           {});
  EXPECT_EQ(owner, (std::vector<int>{0, 0, 1, -1})) << "the last face lies over no object";
}

TEST(AssignFacesToObjects, AStraddlingFaceGoesToTheObjectWithMostOfIt) {
  // [90,120]: 10 px of it in the wall, 20 px in the door.
  EXPECT_EQ(AssignFacesToObjects(WallAndDoor(), {Rect(90, 0, 120, 100)}, {}),
            std::vector<int>{1});
  // [80,110]: 20 px in the wall, 10 in the door; in either order of the objects.
  std::vector<GroundTruthObject> reversed = WallAndDoor();
  std::swap(reversed[0], reversed[1]);
  EXPECT_EQ(AssignFacesToObjects(WallAndDoor(), {Rect(80, 0, 110, 100)}, {}),
            std::vector<int>{0});
  EXPECT_EQ(AssignFacesToObjects(reversed, {Rect(80, 0, 110, 100)}, {}), std::vector<int>{1});
}

TEST(AssignFacesToObjects, AnExactTieGoesToTheObjectListedFirst) {
  std::vector<GroundTruthObject> reversed = WallAndDoor();
  std::swap(reversed[0], reversed[1]);
  EXPECT_EQ(AssignFacesToObjects(WallAndDoor(), {Rect(90, 0, 110, 100)}, {}),
            std::vector<int>{0});
  EXPECT_EQ(AssignFacesToObjects(reversed, {Rect(90, 0, 110, 100)}, {}), std::vector<int>{0});
}

// Wall [0,100]^2 with a poster ("other") [20,40]^2 cut out of it; the face P = [18,42]^2
// holds the poster (400 px^2) and 176 px^2 of wall.
std::vector<GroundTruthObject> WallWithPoster() {
  MultiPolygon wall = Rect(0, 0, 100, 100);
  wall[0].holes.push_back({Vec2(20, 20), Vec2(20, 40), Vec2(40, 40), Vec2(40, 20)});
  return {{1, "wall", wall}, {2, "other", Rect(20, 20, 40, 40)}};
}
std::vector<MultiPolygon> FacesAroundPoster() {
  return {Rect(18, 18, 42, 42),  Rect(0, 0, 18, 100), Rect(42, 0, 100, 100),
          Rect(18, 0, 42, 18), Rect(18, 42, 42, 100)};
}

TEST(AssignFacesToObjects, AFaceMostlyOverAnUnscoredObjectGoesToNothing) {
  const std::vector<int> owner = AssignFacesToObjects(WallWithPoster(), FacesAroundPoster(), {});
  EXPECT_EQ(owner, (std::vector<int>{-1, 0, 0, 0, 0}));
  // The wall's oracle region is the square without P: I = 10000 - 576, |wall| = 9600.
  const RegionScores s = Oracle(WallWithPoster(), FacesAroundPoster());
  EXPECT_NEAR(s.objects[0].matched_iou, 9424.0 / 9600.0, kTolerance);

  // Scored, the poster gets P: IoU 400 / 576.
  RegionMetricOptions with_other;
  with_other.include_other = true;
  const RegionScores t = Oracle(WallWithPoster(), FacesAroundPoster(), {}, with_other);
  EXPECT_NEAR(t.objects[1].matched_iou, 400.0 / 576.0, kTolerance);
  EXPECT_NEAR(t.objects[0].matched_iou, 9424.0 / 9600.0, kTolerance);
}

TEST(AssignFacesToObjects, AFaceMostlyOverASmallExcludedObjectGoesToNothing) {
  // A 10x10 door (100 px^2 < 200) in a wall; the face [0,10]x[0,12] is 100 door, 20 wall.
  MultiPolygon wall = Rect(0, 0, 100, 100);
  const std::vector<GroundTruthObject> objects = {{1, "wall", Rect(0, 10, 100, 100)},
                                                  {2, "door", Rect(0, 0, 10, 10)},
                                                  {3, "wall", Rect(10, 0, 100, 10)}};
  EXPECT_EQ(AssignFacesToObjects(objects, {Rect(0, 0, 10, 12)}, {}), std::vector<int>{-1});
  RegionMetricOptions keep_small;
  keep_small.min_object_area_px2 = 50;
  EXPECT_EQ(AssignFacesToObjects(objects, {Rect(0, 0, 10, 12)}, keep_small),
            std::vector<int>{1});
}

TEST(OracleRegions, AnObjectSplitByALineIsJoinedAgain) {
  // The method would score the larger face (IoU 0.6); the oracle joins both.
  const RegionScores s =
      Oracle(WallAndDoor(), {Rect(0, 0, 60, 100), Rect(60, 0, 100, 100), Rect(100, 0, 150, 100)});
  EXPECT_NEAR(s.objects[0].matched_iou, 1.0, kTolerance);
  EXPECT_NEAR(s.objects[1].matched_iou, 1.0, kTolerance);
  EXPECT_EQ(s.objects[0].matched_region_id, 1) << "the oracle region carries the object's id";
}

TEST(OracleRegions, AStraddlingFaceCostsBothObjectsExactly) {
  // Faces [0,90], [90,120] (to the door), [120,150]: wall = [0,90] -> 9000 / 10000;
  // door = [90,150] -> I 5000, U 6000.
  const RegionScores s = Oracle(
      WallAndDoor(), {Rect(0, 0, 90, 100), Rect(90, 0, 120, 100), Rect(120, 0, 150, 100)});
  EXPECT_NEAR(s.objects[0].matched_iou, 0.9, kTolerance);
  EXPECT_NEAR(s.objects[1].matched_iou, 5.0 / 6.0, kTolerance);
  EXPECT_NEAR(s.all.mean_iou, (0.9 + 5.0 / 6.0) / 2, kTolerance);
}

TEST(OracleRegions, RejectedFacesAreHoles) {
  const std::vector<MultiPolygon> faces = {Rect(0, 0, 60, 100), Rect(60, 0, 100, 100),
                                           Rect(100, 0, 150, 100)};
  // The second wall face rejected: wall = [0,60] -> 0.6. The door's only face rejected: the
  // door has no region and scores 0.
  const RegionScores s = Oracle(WallAndDoor(), faces, {true, false, false});
  EXPECT_NEAR(s.objects[0].matched_iou, 0.6, kTolerance);
  EXPECT_EQ(s.objects[1].matched_region_id, -1);
  EXPECT_DOUBLE_EQ(s.objects[1].matched_iou, 0.0);
  EXPECT_NEAR(s.classes.at("door").mean_iou, 0.0, 0.0);
}

TEST(OracleRegions, RefusesFlagsOfAnotherLength) {
  EXPECT_THROW(OracleRegions(WallAndDoor(), {Rect(0, 0, 1, 1)}, {0, 0}, {}), Error);
  EXPECT_THROW(OracleRegions(WallAndDoor(), {Rect(0, 0, 1, 1)}, {0}, {true, true}), Error);
}

// Regions over WallAndDoor: R1 = [0,40] (wall), gap [40,50], R2 = [50,80] (wall, loses the
// matching), R3 = [80,150] (2000 px^2 of wall + the door). Matching: wall-R1 (0.4) and
// door-R3 (5000 / 7000) beat any other pairing.
std::vector<Region> PiecesWithAGap() {
  return {{10, Rect(0, 0, 40, 100)}, {11, Rect(50, 0, 80, 100)}, {12, Rect(80, 0, 150, 100)}};
}

TEST(DecomposeLoss, HolesFragmentsAbsorbedAndSpillAreExact) {
  const RegionScores scores = ScoreRegions(WallAndDoor(), PiecesWithAGap(), {});
  ASSERT_EQ(scores.objects[0].matched_region_id, 10);
  ASSERT_EQ(scores.objects[1].matched_region_id, 12);
  const std::vector<ObjectLoss> loss = DecomposeLoss(WallAndDoor(), PiecesWithAGap(), scores);
  ASSERT_EQ(loss.size(), 2u);
  // Wall: U = 10000 (R1 inside it); gap 1000, R2 3000, R3's 2000.
  EXPECT_EQ(loss[0].id, 1);
  EXPECT_NEAR(loss[0].shares.holes, 0.1, kTolerance);
  EXPECT_NEAR(loss[0].shares.fragments, 0.3, kTolerance);
  EXPECT_NEAR(loss[0].shares.absorbed, 0.2, kTolerance);
  EXPECT_NEAR(loss[0].shares.spill, 0.0, kTolerance);
  // Door: all of it in R3; R3's 2000 px^2 of wall spill out of U = 7000.
  EXPECT_NEAR(loss[1].shares.holes + loss[1].shares.fragments + loss[1].shares.absorbed, 0.0,
              kTolerance);
  EXPECT_NEAR(loss[1].shares.spill, 2.0 / 7.0, kTolerance);
  for (size_t k = 0; k < loss.size(); ++k)
    EXPECT_NEAR(loss[k].shares.Sum(), 1.0 - scores.objects[k].matched_iou, kTolerance);
}

TEST(DecomposeLoss, AnUnmatchedObjectLosesAllOfItself) {
  // One region over wall and door goes to the wall (IoU 2/3): the door is all absorbed.
  const std::vector<Region> one = {{5, Rect(0, 0, 150, 100)}};
  const RegionScores scores = ScoreRegions(WallAndDoor(), one, {});
  const std::vector<ObjectLoss> loss = DecomposeLoss(WallAndDoor(), one, scores);
  EXPECT_NEAR(loss[1].shares.absorbed, 1.0, kTolerance);
  EXPECT_NEAR(loss[0].shares.spill, 1.0 / 3.0, kTolerance);
  // No region at all: every object is a hole.
  const std::vector<ObjectLoss> none = DecomposeLoss(WallAndDoor(), {}, ScoreRegions(WallAndDoor(), {}, {}));
  EXPECT_NEAR(none[0].shares.holes, 1.0, kTolerance);
  EXPECT_NEAR(none[1].shares.holes, 1.0, kTolerance);
}

TEST(DecomposeLoss, LeavesOutUnscoredObjectsAndRefusesOtherScores) {
  const std::vector<ObjectLoss> loss =
      DecomposeLoss(WallWithPoster(), {}, ScoreRegions(WallWithPoster(), {}, {}));
  ASSERT_EQ(loss.size(), 1u);
  EXPECT_EQ(loss[0].class_name, "wall");
  EXPECT_THROW(DecomposeLoss(WallAndDoor(), PiecesWithAGap(), ScoreRegions(WallAndDoor(), {}, {})),
               Error);
}

TEST(MeanLossByClass, MeansPerClassSumToOneMinusTheClassMeanIou) {
  const RegionScores scores = ScoreRegions(WallAndDoor(), PiecesWithAGap(), {});
  const std::map<std::string, LossShares> mean =
      MeanLossByClass(DecomposeLoss(WallAndDoor(), PiecesWithAGap(), scores));
  ASSERT_EQ(mean.size(), 3u);  // all, door, wall
  EXPECT_NEAR(mean.at("wall").Sum(), 1.0 - scores.classes.at("wall").mean_iou, kTolerance);
  EXPECT_NEAR(mean.at("door").Sum(), 1.0 - scores.classes.at("door").mean_iou, kTolerance);
  EXPECT_NEAR(mean.at("all").Sum(), 1.0 - scores.all.mean_iou, kTolerance);
  EXPECT_NEAR(mean.at("all").holes, 0.05, kTolerance);
}

}  // namespace
}  // namespace lineseg::eval
