// Known answers for stage 9's evidence rule (segmenter/merge/merge.h) against the paper's
// rule, on drawn images whose one line is either a surface boundary, a texture line on one
// surface, or an extension over one shaded surface.
#include "segmenter/merge/merge.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "segmenter/pipeline/polygon_stages.h"

namespace lineseg {
namespace {

constexpr int kWidth = 160;
constexpr int kHeight = 120;
constexpr uint64_t kNoiseSeed = 11;
constexpr double kNoiseSigma = 2.0;  // levels: a clean indoor camera

cv::Mat AddNoise(const cv::Mat& yuv) {
  cv::Mat noise(yuv.size(), CV_16SC3);
  cv::RNG rng(kNoiseSeed);
  rng.fill(noise, cv::RNG::NORMAL, 0, kNoiseSigma);
  cv::Mat out;
  cv::add(yuv, noise, out, cv::noArray(), CV_8UC3);
  return out;
}

// A vertical line at x = 79.5 over the whole height; `segment_length` of it detected from
// the top (120: supported, 20: an unsupported extension).
std::vector<LineSegment> MiddleLine(double segment_length) {
  return {{Vec2(79.5, -0.5), Vec2(79.5, -0.5 + segment_length)}};
}

PolygonStagesOptions Evidence() {
  PolygonStagesOptions o;
  o.merge.rule = MergeRule::kEvidence;
  return o;
}

int Regions(const std::vector<LineSegment>& lines, const cv::Mat& yuv,
            const PolygonStagesOptions& o) {
  const PolygonStagesResult r = SegmentFromLines(lines, yuv, o);
  EXPECT_EQ(r.faces.size(), 2u);
  if (o.merge.rule == MergeRule::kEvidence) EXPECT_EQ(r.merge.num_unassigned_faces, 0);
  return static_cast<int>(r.regions.size());
}

// One matte wall lit from the left: Y falls linearly from 200 to 60 across the image
// (the halves' means differ by 70 levels, far over the paper's 40), same chroma.
cv::Mat ShadedPlane() {
  cv::Mat yuv(kHeight, kWidth, CV_8UC3);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      yuv.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<uint8_t>(200 - 140.0 * x / kWidth),
                                          120, 136);
    }
  }
  return AddNoise(yuv);
}

// Two surfaces of 100 and 120 levels (the same chroma) meeting at x = 79.5: a boundary
// of 20 levels, under the paper's colour threshold 40 and over max_step 12.
cv::Mat TwoSurfaces() {
  cv::Mat yuv(kHeight, kWidth, CV_8UC3, cv::Scalar(100, 120, 136));
  yuv(cv::Rect(80, 0, 80, kHeight)).setTo(cv::Scalar(120, 120, 136));
  return AddNoise(yuv);
}

// One tiled surface of 150 levels with a 2 px dark grout line (90 levels) at x = 79, 80.
cv::Mat GroutLine() {
  cv::Mat yuv(kHeight, kWidth, CV_8UC3, cv::Scalar(150, 118, 140));
  yuv(cv::Rect(79, 0, 2, kHeight)).setTo(cv::Scalar(90, 118, 140));
  return AddNoise(yuv);
}

TEST(EvidenceMerge, ShadedPlaneAcrossAnExtensionIsOneRegion) {
  // The paper's rule: each half spans 70 levels (sigma_w ~ 20 > 8), both fail stage 8 and
  // the wall is a hole; even kept, their means differ by 70 > 40.
  EXPECT_EQ(Regions(MiddleLine(20), ShadedPlane(), PolygonStagesOptions{}), 0);
  EXPECT_EQ(Regions(MiddleLine(20), ShadedPlane(), Evidence()), 1);
}

TEST(EvidenceMerge, UndetectedSurfaceBoundaryStaysApart) {
  EXPECT_EQ(Regions(MiddleLine(20), TwoSurfaces(), PolygonStagesOptions{}), 1);  // paper
  EXPECT_EQ(Regions(MiddleLine(20), TwoSurfaces(), Evidence()), 2);
}

TEST(EvidenceMerge, DetectedGroutLineOnOneSurfaceIsMergedAcross) {
  EXPECT_EQ(Regions(MiddleLine(120), GroutLine(), PolygonStagesOptions{}), 2);  // paper
  EXPECT_EQ(Regions(MiddleLine(120), GroutLine(), Evidence()), 1);
}

TEST(EvidenceMerge, DetectedSurfaceBoundaryStaysApart) {
  EXPECT_EQ(Regions(MiddleLine(120), TwoSurfaces(), Evidence()), 2);
  PolygonStagesOptions o = Evidence();
  o.merge.max_supported_step = 0;  // the paper's "never across a detected segment"
  EXPECT_EQ(Regions(MiddleLine(120), GroutLine(), o), 2);
}

TEST(EvidenceMerge, EdgeStepsMeasureTheContrastAcrossTheEdge) {
  const Arrangement a = BuildArrangement(MiddleLine(120), kWidth, kHeight, {});
  const std::vector<EdgeStep> steps = MeasureEdgeSteps(a, TwoSurfaces(), EdgeStepOptions{});
  int middle = -1;
  for (int e = 0; e < a.NumEdges(); ++e) {
    const HalfEdgeId h(2 * e);
    if (std::abs(a.OriginPosition(h).x() - 79.5) < 1e-9 &&
        std::abs(a.DestPosition(h).x() - 79.5) < 1e-9) {
      middle = e;
    }
  }
  ASSERT_GE(middle, 0);
  // 120 samples of noise 2 on both sides: the mean step is within 4 sigma of
  // 2 sqrt(2) / sqrt(120) = 0.26 levels of the drawn 20 levels.
  EXPECT_EQ(steps[middle].samples, kHeight);
  EXPECT_NEAR(std::abs(steps[middle].step[0]), 20.0, 4 * 0.26);
  EXPECT_NEAR(steps[middle].step[1], 0.0, 4 * 0.26);
  EXPECT_NEAR(StepWeight(steps[middle], MergeOptions{}), 20.0, 4 * 0.26 * 1.8);
  EXPECT_TRUE(std::isinf(StepWeight(EdgeStep{}, MergeOptions{})));
  // The noise term: w - noise_factor * noise_sd, never below 0.
  EdgeStep s;
  s.step = Eigen::Vector3d(3, 4, 0);  // |s| = 5
  s.samples = 20;
  s.noise_sd = 1.5;
  MergeOptions o;
  EXPECT_DOUBLE_EQ(StepWeight(s, o), 5.0);
  o.noise_factor = 2;
  EXPECT_DOUBLE_EQ(StepWeight(s, o), 2.0);
  o.noise_factor = 4;
  EXPECT_DOUBLE_EQ(StepWeight(s, o), 0.0);
  // noise_sd = sigma_n sqrt(5 / samples) for the detrended step.
  const std::vector<EdgeStep> noisy = MeasureEdgeSteps(a, TwoSurfaces(), EdgeStepOptions{}, 2.0);
  EXPECT_DOUBLE_EQ(noisy[middle].noise_sd, 2.0 * std::sqrt(5.0 / kHeight));
}

TEST(EvidenceMerge, NoFaceIsLeftInNoRegion) {
  // A noisy rectangle (fails stage 8) inside a clean wall, bounded by 4 detected lines:
  // the paper's rule leaves it (and the 8 faces of the lines' extensions around it that
  // are clean) as it finds them; the evidence rule leaves no face out.
  cv::Mat yuv(kHeight, kWidth, CV_8UC3, cv::Scalar(140, 120, 136));
  cv::Mat patch(40, 40, CV_8UC3);
  cv::RNG rng(kNoiseSeed);
  rng.fill(patch, cv::RNG::UNIFORM, cv::Scalar(40, 100, 100), cv::Scalar(220, 150, 150));
  patch.copyTo(yuv(cv::Rect(60, 40, 40, 40)));
  const std::vector<LineSegment> box = {{Vec2(59.5, 39.5), Vec2(99.5, 39.5)},
                                        {Vec2(99.5, 39.5), Vec2(99.5, 79.5)},
                                        {Vec2(99.5, 79.5), Vec2(59.5, 79.5)},
                                        {Vec2(59.5, 79.5), Vec2(59.5, 39.5)}};
  const PolygonStagesResult paper = SegmentFromLines(box, yuv, PolygonStagesOptions{});
  EXPECT_EQ(paper.merge.num_unassigned_faces, 1);
  EXPECT_EQ(paper.merge.unassigned_pixels, 40 * 40);
  const PolygonStagesResult evidence = SegmentFromLines(box, yuv, Evidence());
  EXPECT_EQ(evidence.merge.num_unassigned_faces, 0);
  EXPECT_EQ(evidence.merge.unassigned_pixels, 0);
  ASSERT_EQ(evidence.regions.size(), 2u);  // the wall and the patch, on its own
  EXPECT_EQ(evidence.regions[1].pixel_count, 40 * 40);
}

// A door (140 levels, x >= 80) on a wall (100), cut by two undetected extensions, x = 79.5
// and y = 59.5, into four faces: TL, TR (door top), BL, BR (door bottom). Below y = 60 a
// 6 px strip of the wall next to the door (x 74-79) is lit to 137, so the door's bottom
// edge has a step of 3 only, its top edge 40. No noise, no detrending: the steps are exact.
TEST(EvidenceMerge, PooledBoundaryKeepsADoorWhoseFrameIsWeakInOnePlace) {
  cv::Mat yuv(kHeight, kWidth, CV_8UC3, cv::Scalar(100, 120, 136));
  yuv(cv::Rect(80, 0, 80, kHeight)).setTo(cv::Scalar(140, 120, 136));
  yuv(cv::Rect(74, 60, 6, kHeight - 60)).setTo(cv::Scalar(137, 120, 136));
  const std::vector<LineSegment> lines = {{Vec2(79.5, -0.5), Vec2(79.5, 9.5)},
                                          {Vec2(-0.5, 59.5), Vec2(9.5, 59.5)}};
  PolygonStagesOptions o = Evidence();
  o.merge.step.detrend = false;
  o.merge.min_step = 3.5;  // both weak steps (2.8 along TL|BL, 3 along BL|BR) pass
  // Edge by edge: TR|BR (0), TL|BL (2.8), BL|BR (3) join all four faces; the door's
  // top edge (40 > max_step) never gets a say.
  const PolygonStagesResult edges = SegmentFromLines(lines, yuv, o);
  ASSERT_EQ(edges.faces.size(), 4u);
  EXPECT_EQ(edges.regions.size(), 1u);
  // Pooled: the door (TR + BR) and the wall (TL + BL) form first; their boundary's mean
  // step is (60 x 40 + 60 x 3) / 120 = 21.5 > max_step: door and wall stay apart.
  o.merge.pool_boundaries = true;
  const PolygonStagesResult pooled = SegmentFromLines(lines, yuv, o);
  ASSERT_EQ(pooled.regions.size(), 2u);
  EXPECT_EQ(pooled.merge.num_merges, 2);
  EXPECT_EQ(pooled.regions[0].pixel_count + pooled.regions[1].pixel_count, kWidth * kHeight);
  EXPECT_TRUE(pooled.regions[0].pixel_count == 80 * kHeight ||
              pooled.regions[1].pixel_count == 80 * kHeight);
  // With the door's top as weak as its bottom, pooling merges it like the edges do.
  yuv(cv::Rect(74, 0, 6, 60)).setTo(cv::Scalar(137, 120, 136));
  EXPECT_EQ(SegmentFromLines(lines, yuv, o).regions.size(), 1u);
}

// One paint on three faces cut by two detected lines at x = 39.5 and 119.5 (the same surface
// on both sides: merged across), the depth vanishing point v at the image centre (79.5,
// 59.5), the horizon along x, the centre line along y. The margin 0.4 W = 64 px: the left
// face's horizon span [-80, -40] reaches left, the right face's [40, 80] right, the middle
// face's [-40, 40] (and [-60, 60] on the centre line) reaches nothing: the two side walls
// of a corridor and its end.
TEST(EvidenceMerge, DepthSplitKeepsTheTwoSideWallsApart) {
  const cv::Mat yuv = AddNoise(cv::Mat(kHeight, kWidth, CV_8UC3, cv::Scalar(140, 120, 136)));
  const std::vector<LineSegment> lines = {{Vec2(39.5, -0.5), Vec2(39.5, kHeight - 0.5)},
                                          {Vec2(119.5, -0.5), Vec2(119.5, kHeight - 0.5)}};
  DepthAxes axes;
  axes.origin = Vec2(79.5, 59.5);
  for (const bool pooled : {false, true}) {
    PolygonStagesOptions o = Evidence();
    o.merge.pool_boundaries = pooled;
    const PolygonStagesResult plain = SegmentFromLines(lines, yuv, o, &axes);
    ASSERT_EQ(plain.faces.size(), 3u);
    EXPECT_EQ(plain.regions.size(), 1u) << "pooled " << pooled;  // depth_split 0: off
    o.merge.depth_split = 0.4;
    EXPECT_EQ(SegmentFromLines(lines, yuv, o).regions.size(), 1u);  // no frame: off
    const PolygonStagesResult split = SegmentFromLines(lines, yuv, o, &axes);
    ASSERT_EQ(split.regions.size(), 2u) << "pooled " << pooled;
    // The end joins one side wall; the other side wall (40 px wide) stays apart.
    EXPECT_EQ(std::min(split.regions[0].pixel_count, split.regions[1].pixel_count),
              40 * kHeight);
    // A margin past the side walls' reach (0.6 W = 96 px) lets them join again.
    o.merge.depth_split = 0.6;
    EXPECT_EQ(SegmentFromLines(lines, yuv, o, &axes).regions.size(), 1u);
  }
}

TEST(EvidenceMerge, FaceSpansAreTheAxesCrossings) {
  // A 10 x 10 square with v at its centre, and a square the axes miss. The centre line
  // points down and right at 45 degrees: it crosses the first square's corners.
  const Ring square = {Vec2(0, 0), Vec2(10, 0), Vec2(10, 10), Vec2(0, 10)};
  const Ring away = {Vec2(20, 20), Vec2(30, 20), Vec2(30, 30), Vec2(20, 30)};
  DepthAxes axes;
  axes.origin = Vec2(5, 5);
  axes.centre = Vec2(1, 1).normalized();
  const std::vector<FaceSpans> spans =
      MeasureFaceSpans({{FaceId(0), square, 100.0}, {FaceId(1), away, 100.0}}, axes);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_DOUBLE_EQ(spans[0].horizon.t0, -5.0);
  EXPECT_DOUBLE_EQ(spans[0].horizon.t1, 5.0);
  EXPECT_NEAR(spans[0].centre.t0, -5.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(spans[0].centre.t1, 5.0 * std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(spans[1].horizon.Empty());
  EXPECT_FALSE(spans[1].centre.Empty());  // the diagonal runs through it
  EXPECT_NEAR(spans[1].centre.t0, 15.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(spans[1].centre.t1, 25.0 * std::sqrt(2.0), 1e-12);
}

TEST(EvidenceMerge, NeedsTheEdgeSteps) {
  const Arrangement a = BuildArrangement({}, kWidth, kHeight, {});
  MergeOptions o;
  o.rule = MergeRule::kEvidence;
  EXPECT_THROW(MergeFaces(a, {}, o), Error);
  o.max_step = -1;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("merge.max_step"), std::string::npos) << error;
}

}  // namespace
}  // namespace lineseg
