#include "baselines/issa/issa_lines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "baselines/testing/segment_match.h"
#include "core/error.h"

namespace lineseg {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// The Hough cell is 1 deg x 1 px; a drawn edge is found within one cell of the truth, and
// Canny puts the edge pixel on either side of the drawn boundary (another 0.5-1 px).
constexpr double kMaxAngleDeg = 1.5;
constexpr double kMaxOffsetPx = 2.0;
// The supported segment must cover most of the drawn edge: Canny loses ~1-2 px at each
// corner of a filled polygon and the run ends at the last supporting pixel.
constexpr double kMinCoverage = 0.85;

constexpr testing::SegmentMatchTolerance kFound{kMaxAngleDeg, kMaxOffsetPx, kMinCoverage};

void ExpectLineFound(const std::vector<IssaLine>& found, const LineSegment& truth,
                     const char* name) {
  std::vector<LineSegment> segments;
  for (const IssaLine& l : found) segments.push_back(l.segment);
  testing::ExpectSegmentFound(truth, segments, kFound, name);
}

void ExpectAllInBands(const std::vector<IssaLine>& found, const std::vector<AngleBand>& bands) {
  // The segment's angle is recomputed from its endpoints (foot + t * direction, in double):
  // rounding of ~1e-13 rad, far below this slack; a band violation is >= 1 Hough step.
  constexpr double kSlackDeg = 1e-6;
  for (const IssaLine& l : found) {
    const double alpha = l.segment.AngleRad() * kDegPerRad;
    bool inside = false;
    for (const AngleBand& b : bands) {
      inside |= alpha >= b.min_deg - kSlackDeg && alpha <= b.max_deg + kSlackDeg;
      inside |= b.min_deg == 0.0 && alpha >= 180.0 - kSlackDeg;
    }
    EXPECT_TRUE(inside) << "line at " << alpha << " deg (theta " << l.theta_rad * kDegPerRad
                        << ", rho " << l.rho_px << ") lies outside every band";
  }
}

// A corridor-like frame at the paper's 384x288: bright walls, a dark floor trapezoid whose
// two oblique sides run towards a vanishing point near the image centre, and a door on the
// left wall (two vertical jambs).
struct Corridor {
  cv::Mat grey;
  LineSegment left_floor{Vec2(20, 287), Vec2(150, 160)};
  LineSegment right_floor{Vec2(364, 287), Vec2(234, 160)};
  LineSegment left_jamb{Vec2(59.5, 60), Vec2(59.5, 200)};
  LineSegment right_jamb{Vec2(90.5, 60), Vec2(90.5, 200)};
};

Corridor DrawCorridor() {
  Corridor c;
  c.grey = cv::Mat(288, 384, CV_8UC1, cv::Scalar(170));
  const std::vector<cv::Point> floor = {{20, 287}, {150, 160}, {234, 160}, {364, 287}};
  cv::fillPoly(c.grey, std::vector<std::vector<cv::Point>>{floor}, cv::Scalar(70));
  cv::rectangle(c.grey, cv::Point(60, 60), cv::Point(90, 200), cv::Scalar(30), cv::FILLED);
  return c;
}

TEST(IssaLines, FindsDoorJambsAndFloorBoundariesOfACorridor) {
  const Corridor c = DrawCorridor();
  const IssaLineOptions options;
  const std::vector<IssaLine> found = DetectIssaLinesDetailed(c.grey, options);
  ExpectLineFound(found, c.left_floor, "left floor boundary");
  ExpectLineFound(found, c.right_floor, "right floor boundary");
  ExpectLineFound(found, c.left_jamb, "left door jamb");
  ExpectLineFound(found, c.right_jamb, "right door jamb");
  ExpectAllInBands(found, options.bands);
  // The drawing has 8 straight edges (4 floor sides, 4 door sides; the floor's bottom side
  // is the image border, where Canny finds nothing). NMS must leave one line per edge, not
  // a fan of echoes.
  EXPECT_LE(found.size(), 8u);
  for (size_t i = 1; i < found.size(); ++i) EXPECT_GE(found[i - 1].votes, found[i].votes);
}

TEST(IssaLines, PlainSegmentsAreTheSupportedExtents) {
  const Corridor c = DrawCorridor();
  const IssaLineOptions options;
  const std::vector<IssaLine> detailed = DetectIssaLinesDetailed(c.grey, options);
  const std::vector<LineSegment> plain = DetectIssaLines(c.grey, options);
  ASSERT_EQ(plain.size(), detailed.size());
  for (size_t i = 0; i < plain.size(); ++i) {
    EXPECT_EQ(plain[i].p0, detailed[i].segment.p0);
    EXPECT_EQ(plain[i].p1, detailed[i].segment.p1);
    // The segment lies on its Hough line: rho = x cos(theta) + y sin(theta) at both ends
    // (to float precision of the Hough output).
    const double c0 = std::cos(detailed[i].theta_rad), s0 = std::sin(detailed[i].theta_rad);
    EXPECT_NEAR(plain[i].p0.x() * c0 + plain[i].p0.y() * s0, detailed[i].rho_px, 1e-6);
    EXPECT_NEAR(plain[i].p1.x() * c0 + plain[i].p1.y() * s0, detailed[i].rho_px, 1e-6);
    EXPECT_GE(plain[i].Length(), options.min_segment_length_px);
  }
}

TEST(IssaLines, ConstantImageGivesNoLines) {
  const cv::Mat grey(288, 384, CV_8UC1, cv::Scalar(128));
  EXPECT_TRUE(DetectIssaLines(grey, IssaLineOptions()).empty());
}

TEST(IssaLines, LineOutsideTheBandsIsNotReturned) {
  // A dark half-plane whose boundary runs at 14 deg from the horizontal: inside the gap
  // (8, 20) of the default bands.
  cv::Mat grey(288, 384, CV_8UC1, cv::Scalar(200));
  const double slope = std::tan(14.0 / kDegPerRad);
  std::vector<cv::Point> dark = {{0, 100}, {383, static_cast<int>(std::lround(100 + 383 * slope))},
                                 {383, 287}, {0, 287}};
  cv::fillPoly(grey, std::vector<std::vector<cv::Point>>{dark}, cv::Scalar(40));
  IssaLineOptions options;
  EXPECT_TRUE(DetectIssaLinesDetailed(grey, options).empty());

  // The same image with a band around 14 deg: the line is there to be found, so the empty
  // result above is the band's doing.
  options.bands.push_back({10.0, 18.0});
  const std::vector<IssaLine> found = DetectIssaLinesDetailed(grey, options);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].DirectionDeg(), 14.0, kMaxAngleDeg);
}

TEST(IssaLines, EveryLineLiesInItsBandsOnSeededClutter) {
  // Blurred seeded noise gives Canny edges in every direction; with narrow custom bands the
  // Hough finds some lines, and all of them must lie in those bands.
  cv::Mat noise(288, 384, CV_8UC1);
  cv::RNG rng(20260214);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 2.0);
  // Add some structure in many directions so that all bands have candidates.
  for (int i = 0; i < 24; ++i) {
    const double a = i * 7.5 / kDegPerRad;
    const cv::Point p(192 + static_cast<int>(150 * std::cos(a)), 144 + static_cast<int>(130 * std::sin(a)));
    const cv::Point q(192 - static_cast<int>(150 * std::cos(a)), 144 - static_cast<int>(130 * std::sin(a)));
    cv::line(noise, p, q, cv::Scalar(i % 2 ? 255 : 0), 2);
  }
  IssaLineOptions options;
  options.bands = {{0.0, 3.0}, {40.0, 50.0}, {88.0, 92.0}, {130.0, 140.0}, {177.0, 180.0}};
  options.edges.low_threshold = 20;
  options.edges.high_threshold = 60;
  options.max_lines = 200;
  const std::vector<IssaLine> found = DetectIssaLinesDetailed(noise, options);
  EXPECT_GE(found.size(), 4u);
  ExpectAllInBands(found, options.bands);
  for (const IssaLine& l : found) {
    bool inside = false;
    for (const AngleBand& b : options.bands)
      inside |= b.Contains(l.DirectionDeg()) || (b.min_deg == 0.0 && l.DirectionDeg() > 179.999);
    EXPECT_TRUE(inside) << l.DirectionDeg();
  }
}

TEST(IssaLines, CapKeepsTheStrongestLines) {
  const Corridor c = DrawCorridor();
  IssaLineOptions options;
  const std::vector<IssaLine> all = DetectIssaLinesDetailed(c.grey, options);
  ASSERT_GE(all.size(), 3u);
  options.max_lines = 2;
  const std::vector<IssaLine> capped = DetectIssaLinesDetailed(c.grey, options);
  ASSERT_EQ(capped.size(), 2u);
  for (size_t i = 0; i < capped.size(); ++i) {
    EXPECT_FLOAT_EQ(capped[i].rho_px, all[i].rho_px);
    EXPECT_FLOAT_EQ(capped[i].theta_rad, all[i].theta_rad);
  }
}

TEST(IssaLines, SupportedExtentStopsAtALargeGap) {
  // One vertical edge with a 30-px gap (a doorway, say): the segment is the longer piece,
  // not the span of both pieces.
  cv::Mat grey(288, 384, CV_8UC1, cv::Scalar(200));
  cv::rectangle(grey, cv::Point(100, 20), cv::Point(383, 150), cv::Scalar(40), cv::FILLED);
  cv::rectangle(grey, cv::Point(100, 180), cv::Point(383, 230), cv::Scalar(40), cv::FILLED);
  IssaLineOptions options;
  options.bands = {{85.0, 95.0}};
  const std::vector<IssaLine> found = DetectIssaLinesDetailed(grey, options);
  ASSERT_EQ(found.size(), 1u);
  const double y0 = std::min(found[0].segment.p0.y(), found[0].segment.p1.y());
  const double y1 = std::max(found[0].segment.p0.y(), found[0].segment.p1.y());
  // Canny loses up to ~2 px at the corners of a filled rectangle.
  EXPECT_NEAR(y0, 20, 2.5);
  EXPECT_NEAR(y1, 150, 2.5);
}

TEST(IssaLines, RefitRemovesTheHoughQuantizationOfANoisyEdge) {
  // A horizontal step edge 80 px long with seeded sensor noise: Canny's pixels alternate
  // between the two rows beside the step, so a tilted Hough cell can collect more votes
  // than the true one. The refit must bring the line back to the true direction.
  cv::Mat grey(288, 384, CV_8UC1, cv::Scalar(180));
  cv::rectangle(grey, cv::Point(100, 100), cv::Point(179, 200), cv::Scalar(80), cv::FILLED);
  cv::Mat noise(grey.size(), CV_16SC1);
  cv::RNG rng(2026);
  rng.fill(noise, cv::RNG::NORMAL, 0, 3.0);
  cv::add(grey, noise, grey, cv::noArray(), CV_8UC1);
  IssaLineOptions options;
  options.bands = {{0.0, 8.0}, {172.0, 180.0}};
  // Edge thresholds fixed here (well above the noise's gradients), so the test is about the
  // refit and not about the tuning of the edge stage's defaults.
  options.edges.low_threshold = 40.0;
  options.edges.high_threshold = 100.0;
  const std::vector<IssaLine> refined = DetectIssaLinesDetailed(grey, options);
  options.refine = false;
  const std::vector<IssaLine> raw = DetectIssaLinesDetailed(grey, options);
  ASSERT_EQ(refined.size(), 2u);  // top and bottom of the rectangle
  ASSERT_EQ(raw.size(), 2u);
  // n = 80 support pixels along L = 80 px, spread over the two rows beside the step
  // (perpendicular sigma ~0.5 px): the TLS direction's standard error is about
  // sigma * sqrt(12 / n) / L = 0.0024 rad = 0.14 deg; 0.5 deg is ~3.5 sigma, still well
  // below the 1-deg Hough step the refit is there to beat.
  constexpr double kMaxRefinedErrorDeg = 0.5;
  for (const IssaLine& l : refined) {
    EXPECT_LE(AngleBetweenRad(l.theta_rad, std::numbers::pi / 2) * kDegPerRad, kMaxRefinedErrorDeg);
    const double y = 0.5 * (l.segment.p0.y() + l.segment.p1.y());
    EXPECT_TRUE(std::abs(y - 99.5) <= 1.0 || std::abs(y - 200.5) <= 1.0) << y;
  }
  // Raw lines stay on the 1-deg grid.
  for (const IssaLine& l : raw) {
    const double deg = l.theta_rad * kDegPerRad;
    EXPECT_NEAR(deg, std::round(deg), 1e-9);
  }
}

TEST(IssaLines, CheckRefusesBadOptionsByName) {
  std::string error;
  IssaLineOptions options;
  EXPECT_TRUE(options.Check(&error));
  options.max_lines = 0;
  EXPECT_FALSE(options.Check(&error));
  EXPECT_NE(error.find("max_lines"), std::string::npos) << error;
  options = IssaLineOptions();
  options.bands = {{30.0, 20.0}};
  EXPECT_FALSE(options.Check(&error));
  EXPECT_NE(error.find("bands[0]"), std::string::npos) << error;
  options.bands.clear();
  EXPECT_FALSE(options.Check(&error));
  const cv::Mat grey(10, 10, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(DetectIssaLines(grey, options), Error);
  EXPECT_THROW(DetectIssaLines(cv::Mat(10, 10, CV_8UC3), IssaLineOptions()), Error);
}

}  // namespace
}  // namespace lineseg
