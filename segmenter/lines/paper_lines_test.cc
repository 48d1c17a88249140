#include "segmenter/lines/paper_lines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace lineseg {
namespace {

constexpr double kPi = std::numbers::pi;

// Renders grey(x, y) over pixel areas with 8 x 8 supersampling, so edges are
// anti-aliased like a camera's.
cv::Mat Render(int width, int height, const std::function<double(double, double)>& grey) {
  cv::Mat image(height, width, CV_8UC1);
  constexpr int kSub = 8;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      double sum = 0.0;
      for (int j = 0; j < kSub; ++j) {
        for (int i = 0; i < kSub; ++i) {
          sum += grey(x - 0.5 + (i + 0.5) / kSub, y - 0.5 + (j + 0.5) / kSub);
        }
      }
      image.at<uint8_t>(y, x) = cv::saturate_cast<uint8_t>(sum / (kSub * kSub));
    }
  }
  return image;
}

// Fails loudly unless `found` and `expected` match one to one. A found segment matches an
// expected one when its direction is within max_angle_deg, both its endpoints lie within
// max_perpendicular_px of the expected segment's line, and its extent along that line
// differs from the expected extent by at most max_along_px at either end (endpoint order
// does not matter). Nothing may be left over.
void ExpectSegmentsMatch(const std::vector<LineSegment>& found,
                         const std::vector<LineSegment>& expected, double max_perpendicular_px,
                         double max_along_px, double max_angle_deg) {
  auto describe = [](const LineSegment& s) {
    std::ostringstream o;
    o << "(" << s.p0.x() << "," << s.p0.y() << ")-(" << s.p1.x() << "," << s.p1.y() << ")";
    return o.str();
  };
  auto matches = [&](const LineSegment& f, const LineSegment& e) {
    const Vec2 u = (e.p1 - e.p0).normalized();
    const Vec2 n(-u.y(), u.x());
    if (std::abs((f.p0 - e.p0).dot(n)) > max_perpendicular_px ||
        std::abs((f.p1 - e.p0).dot(n)) > max_perpendicular_px) {
      return false;
    }
    double t0 = (f.p0 - e.p0).dot(u), t1 = (f.p1 - e.p0).dot(u);
    if (t0 > t1) std::swap(t0, t1);
    if (std::abs(t0) > max_along_px || std::abs(t1 - e.Length()) > max_along_px) return false;
    return AngleBetweenRad(f.AngleRad(), e.AngleRad()) * 180.0 / kPi <= max_angle_deg;
  };
  std::vector<bool> used(found.size(), false);
  for (const LineSegment& e : expected) {
    int match = -1;
    for (size_t k = 0; k < found.size(); ++k) {
      if (!matches(found[k], e)) continue;
      EXPECT_EQ(match, -1) << "two found segments match " << describe(e);
      match = static_cast<int>(k);
    }
    EXPECT_NE(match, -1) << "no found segment matches " << describe(e);
    if (match >= 0) {
      EXPECT_FALSE(used[match]) << describe(found[match]) << " matches two expected segments";
      used[match] = true;
    }
  }
  for (size_t k = 0; k < found.size(); ++k) {
    EXPECT_TRUE(used[k]) << "unexpected segment " << describe(found[k]);
  }
}

// Tolerances for drawn shapes. Perpendicular: Canny marks the pixel on one side of a
// step that lies between pixel centres, so a side is found up to 0.5 px off, plus
// anti-aliasing: 1 px. Along a side: the default smoothing (sigma 1) and Canny's 3x3
// Sobel round a corner over about 2 sigma + 2 px, and the chain split drops the rounded
// part: 5 px. Direction: 1 degree.
constexpr double kMaxPerpendicularPx = 1.0;
constexpr double kMaxAlongPx = 5.0;
constexpr double kMaxAngleDeg = 1.0;

PaperLineOptions Defaults() { return PaperLineOptions(); }

TEST(PaperLines, FilledRectangleGivesItsFourSides) {
  // A rectangle covering [60, 260] x [50, 190] in continuous pixel coordinates (its edges
  // fall between pixel centres, on half-integers, so they are not aligned to the grid in
  // the pixel-centre convention), grey 200 on 40.
  const double x0 = 60.5, x1 = 260.5, y0 = 50.5, y1 = 190.5;
  const cv::Mat image = Render(320, 240, [&](double x, double y) {
    return (x >= x0 && x <= x1 && y >= y0 && y <= y1) ? 200.0 : 40.0;
  });
  const LineDetection d = DetectPaperLinesInImage(image, Defaults());
  ExpectSegmentsMatch(d.segments,
                      {{Vec2(x0, y0), Vec2(x1, y0)}, {Vec2(x1, y0), Vec2(x1, y1)},
                       {Vec2(x1, y1), Vec2(x0, y1)}, {Vec2(x0, y1), Vec2(x0, y0)}},
                      kMaxPerpendicularPx, kMaxAlongPx, kMaxAngleDeg);
}

TEST(PaperLines, RotatedRectangleGivesItsFourSides) {
  // The same at 20°: the fit away from the axes.
  const double a = 20.0 * kPi / 180.0;
  const Vec2 c(160, 120), u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
  const double hw = 90, hh = 55;
  const cv::Mat image = Render(320, 240, [&](double x, double y) {
    const Vec2 p = Vec2(x, y) - c;
    return (std::abs(p.dot(u)) <= hw && std::abs(p.dot(v)) <= hh) ? 190.0 : 50.0;
  });
  const LineDetection d = DetectPaperLinesInImage(image, Defaults());
  const Vec2 k[4] = {c - hw * u - hh * v, c + hw * u - hh * v, c + hw * u + hh * v,
                     c - hw * u + hh * v};
  ExpectSegmentsMatch(d.segments,
                      {{k[0], k[1]}, {k[1], k[2]}, {k[2], k[3]}, {k[3], k[0]}},
                      kMaxPerpendicularPx, kMaxAlongPx, kMaxAngleDeg);
}

TEST(PaperLines, CrossingLinesGiveTwoLines) {
  // Four quadrants between two crossing lines, grey 40 + 80 per positive side, so the
  // two opposite quadrants with one positive side are both 120 and every boundary is a
  // step of 80. The detector sees two lines, each broken at the crossing, and merging
  // joins the pieces across it.
  const Vec2 c(150.3, 110.7);
  const double a1 = 15.0 * kPi / 180.0, a2 = 105.0 * kPi / 180.0 + 0.2;
  const Vec2 n1(-std::sin(a1), std::cos(a1)), n2(-std::sin(a2), std::cos(a2));
  const cv::Mat image = Render(300, 220, [&](double x, double y) {
    const Vec2 p = Vec2(x, y) - c;
    const bool s1 = p.dot(n1) > 0, s2 = p.dot(n2) > 0;
    return 40.0 + 80.0 * s1 + 80.0 * s2;  // 40, 120, 120, 200
  });
  const LineDetection d = DetectPaperLinesInImage(image, Defaults());
  // The expected lines, clipped to the image minus the border pixels that Canny's
  // aperture does not reach.
  auto clipped = [&](double angle) {
    const Vec2 dir(std::cos(angle), std::sin(angle));
    double t0 = -1e9, t1 = 1e9;
    const double lo[2] = {0.0, 0.0}, hi[2] = {299.0, 219.0};
    for (int k = 0; k < 2; ++k) {
      if (std::abs(dir[k]) < 1e-12) continue;
      double ta = (lo[k] - c[k]) / dir[k], tb = (hi[k] - c[k]) / dir[k];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    return LineSegment{c + t0 * dir, c + t1 * dir};
  };
  // Canny leaves the outermost pixel row of the image: within the named tolerances.
  ExpectSegmentsMatch(d.segments, {clipped(a1), clipped(a2)}, kMaxPerpendicularPx, kMaxAlongPx,
                      kMaxAngleDeg);
}

TEST(PaperLines, ChromaEdgesFindAHueBoundaryOfOneLuma) {
  // A reddish rectangle on a grey background of the same luma (Y 120; U, V 100, 170 on
  // 128, 128): no grey step, so the paper's stages find nothing; with the chroma planes
  // (edges.chroma_gain) its four sides.
  cv::Mat yuv(240, 320, CV_8UC3, cv::Scalar(120, 128, 128));
  yuv(cv::Rect(61, 51, 200, 140)).setTo(cv::Scalar(120, 100, 170));
  cv::Mat bgr;
  cv::cvtColor(yuv, bgr, cv::COLOR_YUV2BGR);
  EXPECT_TRUE(DetectPaperLinesInImage(bgr, Defaults()).segments.empty());
  PaperLineOptions o = Defaults();
  o.edges.chroma_gain = 2.0;
  const double x0 = 60.5, x1 = 260.5, y0 = 50.5, y1 = 190.5;
  ExpectSegmentsMatch(DetectPaperLinesInImage(bgr, o).segments,
                      {{Vec2(x0, y0), Vec2(x1, y0)}, {Vec2(x1, y0), Vec2(x1, y1)},
                       {Vec2(x1, y1), Vec2(x0, y1)}, {Vec2(x0, y1), Vec2(x0, y0)}},
                      kMaxPerpendicularPx, kMaxAlongPx, kMaxAngleDeg);
  // A boundary seen in the grey image and both chroma planes is still one segment a side.
  yuv(cv::Rect(61, 51, 200, 140)).setTo(cv::Scalar(200, 100, 170));
  cv::cvtColor(yuv, bgr, cv::COLOR_YUV2BGR);
  ExpectSegmentsMatch(DetectPaperLinesInImage(bgr, o).segments,
                      {{Vec2(x0, y0), Vec2(x1, y0)}, {Vec2(x1, y0), Vec2(x1, y1)},
                       {Vec2(x1, y1), Vec2(x0, y1)}, {Vec2(x0, y1), Vec2(x0, y0)}},
                      kMaxPerpendicularPx, kMaxAlongPx, kMaxAngleDeg);
  // A grey image has no chroma: the option changes nothing there.
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(DetectPaperLinesInImage(grey, o).segments.size(),
            DetectPaperLinesInImage(grey, Defaults()).segments.size());
  o.edges.chroma_gain = 21;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("edges.chroma_gain"), std::string::npos) << error;
}

TEST(PaperLines, ConstantImageGivesNoLines) {
  const cv::Mat flat(240, 320, CV_8UC1, cv::Scalar(128));
  const LineDetection d = DetectPaperLines(flat, Defaults());
  EXPECT_TRUE(d.segments.empty());
  EXPECT_EQ(cv::countNonZero(d.edges), 0);
}

TEST(PaperLines, SeededNoiseGivesFewLines) {
  // Gaussian noise around 128 (fixed seed). At sd 8 grey levels (a poor camera) the
  // smoothed image has almost no Canny edges and no lines. At sd 25 a third of the
  // pixels are Canny edges, and the detector, which has no statistical validation (unlike
  // LSD or EDLines), keeps some short runs that happen to be straight: about one per
  // 2000 px^2, none longer than 40 px (an eighth of the image width; York Urban's lines
  // are mostly longer), because merging refuses segments less than 60% supported.
  constexpr uint64_t kSeed = 4242;
  for (const int sd : {8, 25}) {
    cv::RNG rng(kSeed);
    cv::Mat noise(240, 320, CV_8UC1);
    rng.fill(noise, cv::RNG::NORMAL, 128, sd);
    const LineDetection d = DetectPaperLinesInImage(noise, Defaults());
    EXPECT_LE(d.segments.size(), sd == 8 ? 2u : 40u) << "sd " << sd;
    for (const LineSegment& s : d.segments) EXPECT_LT(s.Length(), 40.0) << "sd " << sd;
  }
}

TEST(PaperLines, StagesAreConsistent) {
  const cv::Mat image = Render(200, 150, [](double x, double y) { return x > 100.3 ? 180.0 : 60.0; });
  const LineDetection d = DetectPaperLinesInImage(image, Defaults());
  ASSERT_EQ(d.segments.size(), 1u);
  EXPECT_EQ(d.fits.size(), d.segments.size());
  // Thinning only removes edge pixels; every chain point is a thinned pixel.
  EXPECT_EQ(cv::countNonZero(d.thinned & ~d.edges), 0);
  for (const PointChain& chain : d.chains) {
    for (const cv::Point& p : chain.points) EXPECT_TRUE(d.thinned.at<uint8_t>(p) != 0);
  }
  EXPECT_GE(d.ms_edges, 0.0);
  // The step at x = 100.3 is found within 0.5 px (one side of the step).
  EXPECT_NEAR(0.5 * (d.segments[0].p0.x() + d.segments[0].p1.x()), 100.3, 0.8);
}

TEST(PaperLines, RefusesBadInputAndOptions) {
  EXPECT_THROW(DetectPaperLines(cv::Mat(10, 10, CV_8UC3, cv::Scalar(0)), Defaults()), Error);
  PaperLineOptions bad;
  bad.chains.min_length_points = 1;
  std::string error;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_NE(error.find("min_length_points"), std::string::npos);
  EXPECT_THROW(DetectPaperLines(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), bad), Error);
  // Colour 16-bit input goes through Preprocess.
  const LineDetection d =
      DetectPaperLinesInImage(cv::Mat(40, 40, CV_16UC3, cv::Scalar(1000, 2000, 3000)), Defaults());
  EXPECT_TRUE(d.segments.empty());
}

}  // namespace
}  // namespace lineseg
