#include "baselines/line_sources/line_sources.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>

#include "baselines/testing/segment_match.h"
#include "core/error.h"

namespace lineseg {
namespace {

// A side counts as found when one detected segment lies along it (baselines/testing/
// segment_match.h): both of the segment's ends within kMaxOffPx of the side's line,
// direction within kMaxAngleDeg, and its projection covering at least kMinCoverage of the
// side. 1.5 px: detectors that return edge pixels
// sit 0.5 px off a step edge (pixel centres beside it), plus up to 1 px of fitting error
// at the corners; 2 deg: a 1 px end error over a 80 px side is 0.7 deg. Detectors end
// segments a few pixels short of a corner (gradients there are diagonal), so 90% coverage.
constexpr double kMaxOffPx = 1.5;
constexpr double kMaxAngleDeg = 2.0;
constexpr double kMinCoverage = 0.9;

double DegBetween(const LineSegment& a, const LineSegment& b) {
  return AngleBetweenRad(a.AngleRad(), b.AngleRad()) * 180.0 / std::numbers::pi;
}

void ExpectSideFound(const LineSegment& side, const std::vector<LineSegment>& detected,
                     const std::string& source) {
  testing::ExpectSegmentFound(side, detected, {kMaxAngleDeg, kMaxOffPx, kMinCoverage},
                              source + ": side");
}

// A bright (200) rectangle on a dark (50) background covering pixels x0..x1, y0..y1; its
// step edges lie on the pixel boundaries x0 - 0.5, x1 + 0.5, y0 - 0.5, y1 + 0.5.
struct DrawnRectangle {
  cv::Mat image;
  std::vector<LineSegment> sides;
};

DrawnRectangle Rectangle(int x0, int y0, int x1, int y1) {
  DrawnRectangle r;
  r.image = cv::Mat(240, 320, CV_8U, cv::Scalar(50));
  r.image(cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1)).setTo(200);
  const double l = x0 - 0.5, t = y0 - 0.5, rt = x1 + 0.5, b = y1 + 0.5;
  r.sides = {{Vec2(l, t), Vec2(rt, t)}, {Vec2(rt, t), Vec2(rt, b)},
             {Vec2(rt, b), Vec2(l, b)}, {Vec2(l, b), Vec2(l, t)}};
  return r;
}

class EachSource : public ::testing::TestWithParam<std::string> {
 protected:
  LineSourceOptions Options() const {
    LineSourceOptions o;
    o.source = GetParam();
    return o;
  }
};

TEST_P(EachSource, FindsTheFourSidesOfADrawnRectangle) {
  for (const DrawnRectangle& r : {Rectangle(100, 80, 199, 159), Rectangle(61, 47, 250, 190)}) {
    const std::vector<LineSegment> lines = DetectLines(r.image, Options());
    for (const LineSegment& side : r.sides) ExpectSideFound(side, lines, GetParam());
    // Nothing else is in the image: at most two pieces per side.
    EXPECT_LE(lines.size(), 8u) << GetParam();
  }
}

TEST_P(EachSource, FindsARotatedRectangle) {
  // A rectangle rotated by 30 deg (directions 30 and 120 deg, inside ISSA's oblique
  // bands), drawn with 1/256 px vertex precision and anti-aliased
  // edges; cv::fillConvexPoly puts integer coordinates at pixel centres, as we do.
  cv::Mat image(240, 320, CV_8U, cv::Scalar(40));
  const Vec2 c(160.3, 121.7);
  const double a = 30.0 * std::numbers::pi / 180.0;
  const Vec2 u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
  std::vector<Vec2> corners{c - 70 * u - 45 * v, c + 70 * u - 45 * v, c + 70 * u + 45 * v,
                            c - 70 * u + 45 * v};
  constexpr int kShift = 8;
  std::vector<cv::Point> pts;
  for (const Vec2& p : corners) {
    pts.emplace_back(static_cast<int>(std::lround(p.x() * (1 << kShift))),
                     static_cast<int>(std::lround(p.y() * (1 << kShift))));
  }
  cv::fillConvexPoly(image, pts, cv::Scalar(210), cv::LINE_AA, kShift);
  const std::vector<LineSegment> lines = DetectLines(image, Options());
  for (int k = 0; k < 4; ++k) {
    ExpectSideFound({corners[k], corners[(k + 1) % 4]}, lines, GetParam());
  }
}

TEST_P(EachSource, ConstantImageGivesNoLines) {
  const cv::Mat image(240, 320, CV_8U, cv::Scalar(128));
  EXPECT_TRUE(DetectLines(image, Options()).empty()) << GetParam();
}

TEST_P(EachSource, RejectsColourAndEmptyImages) {
  EXPECT_THROW(DetectLines(cv::Mat(10, 10, CV_8UC3, cv::Scalar::all(0)), Options()), Error);
  EXPECT_THROW(DetectLines(cv::Mat(), Options()), Error);
}

// Images of a few pixels (a batch over a photo folder meets thumbnails): no lines or an
// Error, never another exception (fld's OpenCV assertion was one).
TEST_P(EachSource, TinyImagesGiveNoLinesOrAnError) {
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(5, 60), cv::Size(60, 5), cv::Size(6, 6)}) {
    cv::Mat image(size, CV_8U, cv::Scalar(40));
    image(cv::Rect(0, 0, (size.width + 1) / 2, size.height)).setTo(200);
    try {
      DetectLines(image, Options());
    } catch (const Error&) {
      EXPECT_LE(std::min(size.width, size.height), 5) << GetParam() << " " << size;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(LineSources, EachSource, ::testing::ValuesIn(LineSourceNames()),
                         [](const auto& info) { return info.param; });

TEST(LineSources, LsdCoordinatesArePixelCentresAtEveryScale) {
  // Sub-pixel LSD must put the step edge on the pixel boundary (x0 - 0.5 etc.). Without
  // the rescaling correction the error is 0.5/s - 0.5 = 0.5 px at s = 0.5; resampling
  // leaves ~0.1 px, so 0.2 px separates the two.
  constexpr double kSubPixelTolerance = 0.2;
  const DrawnRectangle r = Rectangle(101, 77, 200, 156);
  for (double scale : {1.0, 0.8, 0.5}) {
    LsdSourceOptions o;
    o.scale = scale;
    const std::vector<LineSegment> lines = DetectLinesLsd(r.image, o);
    ASSERT_EQ(lines.size(), 4u) << "scale " << scale;
    for (const LineSegment& side : r.sides) {
      bool found = false;
      for (const LineSegment& d : lines) {
        if (DegBetween(side, d) > kMaxAngleDeg) continue;
        // Distance to the side's infinite line: corners are cut, so not to its ends.
        const Vec2 n = Vec2(-(side.p1 - side.p0).y(), (side.p1 - side.p0).x()).normalized();
        const double off = std::max(std::abs((d.p0 - side.p0).dot(n)),
                                    std::abs((d.p1 - side.p0).dot(n)));
        found = found || off <= kSubPixelTolerance;
      }
      EXPECT_TRUE(found) << "scale " << scale << ": side at (" << side.p0.transpose() << ")";
    }
  }
}

TEST(LineSources, UnknownSourceListsTheValidNames) {
  LineSourceOptions o;
  o.source = "canny";
  try {
    DetectLines(cv::Mat(10, 10, CV_8U, cv::Scalar(0)), o);
    FAIL() << "no Error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'canny'"), std::string::npos) << m;
    for (const std::string& name : LineSourceNames()) {
      EXPECT_NE(m.find(name), std::string::npos) << m;
    }
  }
}

TEST(LineSources, OutOfRangeOptionsNameTheField) {
  LineSourceOptions o;
  std::string error;
  o.source = "lsd";
  o.lsd.scale = 1.5;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("lsd.scale"), std::string::npos) << error;
  o = LineSourceOptions();
  o.source = "houghp";
  o.houghp.canny_aperture = 4;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("houghp.canny_aperture"), std::string::npos) << error;
  EXPECT_THROW(DetectLines(cv::Mat(10, 10, CV_8U, cv::Scalar(0)), o), Error);
  o = LineSourceOptions();
  o.source = "edlines";
  o.edlines.scan_interval = 0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("edlines.scan_interval"), std::string::npos) << error;
  o = LineSourceOptions();
  o.source = "fld";
  o.fld.canny_high = 10;  // below canny_low = 50
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("fld.canny_high"), std::string::npos) << error;
  for (const std::string& name : LineSourceNames()) {
    o = LineSourceOptions();
    o.source = name;
    EXPECT_TRUE(o.Check(&error)) << name << ": " << error;
  }
}

}  // namespace
}  // namespace lineseg
