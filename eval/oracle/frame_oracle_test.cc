#include "eval/oracle/frame_oracle.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/polygon_ops.h"

namespace lineseg::eval {
namespace {

constexpr int kWidth = 192;
constexpr int kHeight = 144;


// A wall with a door (pixels x 70..119, y 40..143, touching the bottom), seeded sensor
// noise (sigma 2 levels). With `ramp_door` the door is a vertical ramp from 20 to 110
// grey levels: its standard deviation (~26 levels) fails stage 8 (sigma_w <= 8), its
// gradient (under 1 level a pixel) starts no Canny edge, and its edges against the wall
// (55..145 levels) are all detected.
cv::Mat WallAndDoorImage(bool ramp_door) {
  cv::Mat bgr(kHeight, kWidth, CV_8UC3, cv::Scalar(160, 165, 170));
  for (int y = 40; y < kHeight; ++y) {
    const double v = ramp_door ? 20 + 90.0 * (y - 40) / (kHeight - 41) : 60;
    bgr(cv::Rect(70, y, 50, 1)).setTo(cv::Scalar(v, v, v));
  }
  cv::Mat noise(kHeight, kWidth, CV_16SC3);
  cv::RNG rng(12);
  rng.fill(noise, cv::RNG::NORMAL, 0, 2.0);
  cv::Mat out;
  cv::add(bgr, noise, out, cv::noArray(), CV_8UC3);
  return out;
}

// Its ground truth: the door, the wall around it, and the door's three edges as lines.
scenegen::GroundTruth WallAndDoorTruth() {
  scenegen::GroundTruth gt;
  gt.width = kWidth;
  gt.height = kHeight;
  // Pixel (i, j) covers [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5] (core/geometry.h).
  const double x0 = 69.5, x1 = 119.5, y0 = 39.5, y1 = kHeight - 0.5;
  const MultiPolygon door = {
      Polygon{{Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)}, {}}};
  gt.objects.push_back({1, scenegen::ObjectClass::kWall,
                        Difference({Polygon{ImageRectangle(kWidth, kHeight), {}}}, door), 0});
  gt.objects.push_back({2, scenegen::ObjectClass::kDoor, door, 0});
  gt.lines = {{{Vec2(x0, y0), Vec2(x0, y1)}, "door-frame"},
              {{Vec2(x1, y0), Vec2(x1, y1)}, "door-frame"},
              {{Vec2(x0, y0), Vec2(x1, y0)}, "door-frame"}};
  return gt;
}

struct MethodRun {
  Segmentation segmentation;
  RegionScores scores;
};

MethodRun Segment(const cv::Mat& image, const scenegen::GroundTruth& gt,
            const PaperSegmenterOptions& options = {}) {
  MethodRun r;
  r.segmentation = SegmentImage(image, options);
  r.scores = ScoreRegions(MetricObjects(gt), r.segmentation.regions, {});
  return r;
}

// Ground-truth lines lie exactly on the objects' edges, and the arrangement snaps only
// where lines meet (axis-aligned here): the faces are the objects up to Clipper rounding.
constexpr double kExactIou = 1e-5;
// Detected lines are within about half a pixel of the drawn edges (segmenter/pipeline
// tests): half a pixel round the 50 x 104 door changes its area by ~3%.
constexpr double kMinDetectedIoU = 0.9;

TEST(ComputeFrameOracle, CeilingsOfAPlainDoorAreItsFaces) {
  const scenegen::GroundTruth gt = WallAndDoorTruth();
  const PaperSegmenterOptions options;
  const MethodRun run = Segment(WallAndDoorImage(false), gt, options);
  const FrameOracle o =
      ComputeFrameOracle(gt, WallAndDoorImage(false), run.segmentation, run.scores, &options, {});
  ASSERT_TRUE(o.ceilings.has_value());
  const OracleCeilings& c = *o.ceilings;
  for (const char* cls : {"wall", "door"}) {
    EXPECT_NEAR(c.gt_lines.classes.at(cls).mean_iou, 1.0, kExactIou) << cls;
    EXPECT_GE(c.detected_lines.classes.at(cls).mean_iou, kMinDetectedIoU) << cls;
    EXPECT_GE(c.kept_faces.classes.at(cls).mean_iou, kMinDetectedIoU) << cls;
  }
  // Three lines extended across the image: 6 faces (left, right of the door, above it in
  // three columns, and the door).
  EXPECT_EQ(c.n_gt_faces, 6);
  EXPECT_GE(c.n_detected_faces, 6);
  EXPECT_LE(c.n_kept_faces, c.n_detected_faces);
  ASSERT_EQ(o.loss.size(), 2u);
  for (size_t k = 0; k < o.loss.size(); ++k)
    EXPECT_NEAR(o.loss[k].shares.Sum(), 1.0 - run.scores.objects[k].matched_iou, kExactIou);
}

TEST(ComputeFrameOracle, AFaceStageEightRejectsIsAHoleOfTheKeptCeiling) {
  const scenegen::GroundTruth gt = WallAndDoorTruth();
  const PaperSegmenterOptions options;
  const cv::Mat image = WallAndDoorImage(true);
  const MethodRun run = Segment(image, gt, options);
  const FrameOracle o = ComputeFrameOracle(gt, image, run.segmentation, run.scores, &options, {});
  ASSERT_TRUE(o.ceilings.has_value());
  EXPECT_GE(o.ceilings->detected_lines.classes.at("door").mean_iou, kMinDetectedIoU);
  EXPECT_EQ(o.ceilings->kept_faces.classes.at("door").mean_iou, 0.0);
  EXPECT_GE(o.ceilings->kept_faces.classes.at("wall").mean_iou, kMinDetectedIoU);
  // The method leaves the door out too: it is (almost) all hole.
  ASSERT_EQ(o.loss.size(), 2u);
  EXPECT_EQ(o.loss[1].class_name, "door");
  EXPECT_GE(o.loss[1].shares.holes, kMinDetectedIoU);
}

TEST(ComputeFrameOracle, APixelMethodGetsOnlyTheLossDecomposition) {
  const scenegen::GroundTruth gt = WallAndDoorTruth();
  const MethodRun run = Segment(WallAndDoorImage(false), gt);
  const FrameOracle o =
      ComputeFrameOracle(gt, WallAndDoorImage(false), run.segmentation, run.scores, nullptr, {});
  EXPECT_FALSE(o.ceilings.has_value());
  EXPECT_EQ(o.loss.size(), 2u);
}

TEST(ComputeFrameOracle, RefusesARunItsReplayDoesNotReproduce) {
  const scenegen::GroundTruth gt = WallAndDoorTruth();
  const PaperSegmenterOptions options;
  MethodRun run = Segment(WallAndDoorImage(false), gt, options);
  ASSERT_GE(run.segmentation.regions.size(), 2u);
  run.segmentation.regions.pop_back();
  run.scores = ScoreRegions(MetricObjects(gt), run.segmentation.regions, {});
  try {
    ComputeFrameOracle(gt, WallAndDoorImage(false), run.segmentation, run.scores, &options, {});
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not give its regions"), std::string::npos)
        << e.what();
  }
}

TEST(ComputeFrameOracle, RefusesADownscaledFrame) {
  const scenegen::GroundTruth gt = WallAndDoorTruth();
  PaperSegmenterOptions options;
  options.max_megapixels = 0.01;  // 10000 px < 192 x 144
  const MethodRun run = Segment(WallAndDoorImage(false), gt, options);
  EXPECT_THROW(
      ComputeFrameOracle(gt, WallAndDoorImage(false), run.segmentation, run.scores, &options, {}),
      Error);
}

TEST(FacesOf, ReadsEveryBoundedFaceAndItsStageEightDecision) {
  const cv::Mat image = WallAndDoorImage(true);
  PreprocessOptions pre;
  pre.compute_yuv = true;
  const PolygonStagesResult stages = SegmentFromLines(
      {{Vec2(69.5, 39.5), Vec2(69.5, 143.5)}}, Preprocess(image, pre).yuv, PolygonStagesOptions{});
  const ArrangementFaces faces = FacesOf(stages);
  ASSERT_EQ(faces.faces.size(), 2u) << "one line across the image";
  double area = 0;
  for (const MultiPolygon& f : faces.faces) area += Area(f);
  EXPECT_NEAR(area, kWidth * kHeight, 1e-6);
  // The left face is plain wall (kept); the right one holds the ramp (rejected).
  const int left = BoundsOf(faces.faces[0]).x1 < 70 ? 0 : 1;
  EXPECT_TRUE(faces.kept[left]);
  EXPECT_FALSE(faces.kept[1 - left]);
}

}  // namespace
}  // namespace lineseg::eval
