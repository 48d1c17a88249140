#include "eval/metrics/region_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace lineseg {
namespace {

// Clipper rounds vertices to 1/1024 px; for shapes of ~100 px side the relative error of
// an area ratio stays below 1e-5.
constexpr double kIouTolerance = 1e-5;

MultiPolygon Rect(double x0, double y0, double x1, double y1) {
  return {Polygon{{Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)}, {}}};
}

TEST(ScoreRegions, IdenticalPolygonsScorePerfectly) {
  const std::vector<GroundTruthObject> gt{{1, "floor", Rect(0, 200, 384, 288)},
                                          {2, "wall", Rect(0, 0, 100, 200)}};
  const std::vector<Region> pred{{7, Rect(0, 0, 100, 200)},
                                          {8, Rect(0, 200, 384, 288)}};
  const RegionScores s = ScoreRegions(gt, pred, RegionMetricOptions());
  ASSERT_EQ(s.all.objects, 2);
  EXPECT_EQ(s.objects[0].matched_region_id, 8);
  EXPECT_EQ(s.objects[1].matched_region_id, 7);
  EXPECT_NEAR(s.all.mean_iou, 1.0, kIouTolerance);
  EXPECT_DOUBLE_EQ(s.all.recall, 1.0);
  EXPECT_NEAR(s.all.covering, 1.0, kIouTolerance);
  EXPECT_DOUBLE_EQ(s.all.mean_over_segmentation, 1.0);
  EXPECT_DOUBLE_EQ(s.all.mean_under_segmentation, 1.0);
  EXPECT_NEAR(s.classes.at("floor").mean_iou, 1.0, kIouTolerance);
  EXPECT_EQ(s.classes.at("door").objects, 0);
  EXPECT_TRUE(std::isnan(s.classes.at("door").mean_iou));
  EXPECT_EQ(s.matched_regions, 2);
}

TEST(ScoreRegions, ObjectSplitInTwoHalvesIsOverSegmented) {
  const std::vector<GroundTruthObject> gt{{1, "wall", Rect(0, 0, 100, 50)}};
  const std::vector<Region> pred{{1, Rect(0, 0, 50, 50)}, {2, Rect(50, 0, 100, 50)}};
  const RegionScores s = ScoreRegions(gt, pred, RegionMetricOptions());
  EXPECT_EQ(s.objects[0].over_segmentation, 2);
  EXPECT_NEAR(s.objects[0].matched_iou, 0.5, kIouTolerance);
  EXPECT_NEAR(s.all.covering, 0.5, kIouTolerance);
  // Recall at IoU >= 0.5: 0.5 is at the threshold; Clipper's rounding may land on
  // either side of it, so the test does not depend on it. One region stays unmatched.
  EXPECT_EQ(s.matched_regions, 1);
  EXPECT_EQ(s.regions[0].under_segmentation + s.regions[1].under_segmentation, 2)
      << "each half covers exactly half the object, the documented threshold";
}

TEST(ScoreRegions, OneRegionOverTwoObjectsIsUnderSegmented) {
  const std::vector<GroundTruthObject> gt{{1, "wall", Rect(0, 0, 60, 100)},
                                          {2, "door", Rect(60, 0, 100, 100)}};
  const std::vector<Region> pred{{5, Rect(0, 0, 100, 100)}};
  const RegionScores s = ScoreRegions(gt, pred, RegionMetricOptions());
  EXPECT_EQ(s.regions[0].under_segmentation, 2);
  EXPECT_DOUBLE_EQ(s.all.mean_under_segmentation, 2.0);
  // The single region goes to the wall (IoU 0.6 > 0.4); the door is unmatched and scores 0.
  EXPECT_EQ(s.objects[0].matched_region_id, 5);
  EXPECT_NEAR(s.objects[0].matched_iou, 0.6, kIouTolerance);
  EXPECT_EQ(s.objects[1].matched_region_id, -1);
  EXPECT_DOUBLE_EQ(s.objects[1].matched_iou, 0.0);
  EXPECT_NEAR(s.objects[1].best_iou, 0.4, kIouTolerance);
  EXPECT_NEAR(s.all.mean_iou, 0.3, kIouTolerance);
  EXPECT_DOUBLE_EQ(s.all.recall, 0.5);
  // Covering: (6000 * 0.6 + 4000 * 0.4) / 10000 = 0.52 (best IoU, not one-to-one).
  EXPECT_NEAR(s.all.covering, 0.52, kIouTolerance);
  // The region lies mostly (60%) inside the wall, not inside the door.
  EXPECT_EQ(s.objects[0].over_segmentation, 1);
  EXPECT_EQ(s.objects[1].over_segmentation, 0);
}

TEST(ScoreRegions, PartialOverlapGivesTheExactIoU) {
  // Object [0,100]x[0,100], region [50,150]x[0,100]: I = 5000, U = 15000, IoU = 1/3.
  const RegionScores s = ScoreRegions({{1, "door", Rect(0, 0, 100, 100)}},
                                      {{1, Rect(50, 0, 150, 100)}}, RegionMetricOptions());
  EXPECT_NEAR(s.objects[0].matched_iou, 1.0 / 3.0, kIouTolerance);
  EXPECT_DOUBLE_EQ(s.all.recall, 0.0);
}

TEST(ScoreRegions, HolesAreHonoured) {
  // A wall with a door-shaped hole; the prediction fills the whole wall rectangle.
  MultiPolygon wall = Rect(0, 0, 100, 100);
  wall[0].holes.push_back({Vec2(20, 20), Vec2(20, 100), Vec2(50, 100), Vec2(50, 20)});
  const std::vector<GroundTruthObject> gt{{1, "wall", wall}, {2, "door", Rect(20, 20, 50, 100)}};
  const std::vector<Region> pred{{1, Rect(0, 0, 100, 100)}, {2, Rect(20, 20, 50, 100)}};
  const RegionScores s = ScoreRegions(gt, pred, RegionMetricOptions());
  // |wall| = 10000 - 2400 = 7600 inside a 10000 region.
  EXPECT_NEAR(s.objects[0].area, 7600.0, 1e-3);
  EXPECT_NEAR(s.objects[0].matched_iou, 0.76, kIouTolerance);
  EXPECT_EQ(s.objects[0].matched_region_id, 1);
  EXPECT_NEAR(s.objects[1].matched_iou, 1.0, kIouTolerance);
}

TEST(ScoreRegions, SmallAndOtherObjectsAreExcludedAndCounted) {
  const std::vector<GroundTruthObject> gt{{1, "wall", Rect(0, 0, 100, 100)},
                                          {2, "door", Rect(0, 0, 10, 10)},       // 100 px^2
                                          {3, "other", Rect(50, 50, 90, 90)}};   // a poster
  const std::vector<Region> pred{{1, Rect(0, 0, 100, 100)}};
  RegionMetricOptions options;
  RegionScores s = ScoreRegions(gt, pred, options);
  EXPECT_EQ(s.all.objects, 1);
  EXPECT_EQ(s.all.excluded_small, 1);
  EXPECT_EQ(s.excluded_other_objects, 1);
  EXPECT_EQ(s.objects[1].excluded, "small");
  EXPECT_EQ(s.objects[2].excluded, "other");
  EXPECT_EQ(s.classes.at("door").excluded_small, 1);
  EXPECT_EQ(s.classes.count("other"), 0u);
  EXPECT_NEAR(s.all.mean_iou, 1.0, kIouTolerance);

  options.include_other = true;
  options.min_object_area_px2 = 50.0;
  s = ScoreRegions(gt, pred, options);
  EXPECT_EQ(s.all.objects, 3);
  EXPECT_EQ(s.classes.at("other").objects, 1);
  EXPECT_DOUBLE_EQ(s.classes.at("other").mean_iou, 0.0);  // the one region went to the wall
}

TEST(ScoreRegions, MatchingIsOneToOneAndMaximisesTheTotal) {
  // Objects A=[0,100]x[0,100], B=[100,200]x[0,100]. Region r0=[0,150]x[0,100] has
  // IoU(A)=2/3 and IoU(B)=1/3; region r1=[100,200]x[0,100] equals B. Giving r0 to A
  // and r1 to B (2/3 + 1) beats any other choice.
  const std::vector<GroundTruthObject> gt{{10, "wall", Rect(0, 0, 100, 100)},
                                          {11, "wall", Rect(100, 0, 200, 100)}};
  const std::vector<Region> pred{{0, Rect(0, 0, 150, 100)},
                                          {1, Rect(100, 0, 200, 100)}};
  const RegionScores s = ScoreRegions(gt, pred, RegionMetricOptions());
  EXPECT_EQ(s.objects[0].matched_region_id, 0);
  EXPECT_EQ(s.objects[1].matched_region_id, 1);
  EXPECT_NEAR(s.all.mean_iou, (2.0 / 3.0 + 1.0) / 2.0, kIouTolerance);
}

TEST(ScoreRegions, NoRegionsScoresZero) {
  const RegionScores s =
      ScoreRegions({{1, "floor", Rect(0, 0, 100, 100)}}, {}, RegionMetricOptions());
  EXPECT_DOUBLE_EQ(s.all.mean_iou, 0.0);
  EXPECT_DOUBLE_EQ(s.all.recall, 0.0);
  EXPECT_DOUBLE_EQ(s.all.covering, 0.0);
  EXPECT_TRUE(std::isnan(s.all.mean_under_segmentation));
}

TEST(ScoreRegions, RejectsBadOptionsAndRepeatedIds) {
  RegionMetricOptions bad;
  bad.recall_min_iou = 0.0;
  std::string error;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_NE(error.find("recall_min_iou"), std::string::npos) << error;
  EXPECT_THROW(ScoreRegions({}, {}, bad), Error);
  EXPECT_THROW(ScoreRegions({{1, "wall", Rect(0, 0, 1, 1)}, {1, "door", Rect(0, 0, 1, 1)}}, {},
                            RegionMetricOptions()),
               Error);
}

}  // namespace
}  // namespace lineseg
