#include "segmenter/thinning/thinning.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "core/error.h"

namespace lineseg {
namespace {

// Builds a binary image from rows of '#' (foreground) and '.' (background).
cv::Mat FromPicture(const std::vector<std::string>& rows) {
  cv::Mat m(static_cast<int>(rows.size()), static_cast<int>(rows[0].size()), CV_8UC1,
            cv::Scalar(0));
  for (int y = 0; y < m.rows; ++y) {
    for (int x = 0; x < m.cols; ++x) m.at<uint8_t>(y, x) = rows[y][x] == '#' ? 255 : 0;
  }
  return m;
}

int Components8(const cv::Mat& binary) {
  cv::Mat labels;
  return cv::connectedComponents(binary, labels, 8) - 1;  // minus the background
}

// No foreground pixel is hit by any L or staircase element: the map is fully thinned.
void ExpectStable(const cv::Mat& thinned) {
  cv::Mat padded;
  cv::copyMakeBorder(thinned, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  const auto l = GolayLElements();
  const auto d = StaircaseElements();
  for (int y = 1; y + 1 < padded.rows; ++y) {
    for (int x = 1; x + 1 < padded.cols; ++x) {
      const uint8_t* p = padded.ptr<uint8_t>(y) + x;
      if (!*p) continue;
      const uint8_t code = NeighbourhoodCode(p, static_cast<int>(padded.step));
      for (const auto& e : l) EXPECT_FALSE(e.Hits(code)) << "L hit at " << x - 1 << "," << y - 1;
      for (const auto& e : d) EXPECT_FALSE(e.Hits(code)) << "D hit at " << x - 1 << "," << y - 1;
    }
  }
}

TEST(Thinning, ElementsAreThePicturesInTheHeader) {
  // Bit order E, NE, N, NW, W, SW, S, SE.
  const auto l = GolayLElements();
  EXPECT_EQ(l[0].foreground, 0b11100000);  // SW, S, SE
  EXPECT_EQ(l[0].background, 0b00001110);  // NE, N, NW
  EXPECT_EQ(l[1].foreground, 0b11000001);  // S, SE, E
  EXPECT_EQ(l[1].background, 0b00011100);  // N, NW, W
  const auto d = StaircaseElements();
  EXPECT_EQ(d[0].foreground, 0b00010100);  // N, W
  EXPECT_EQ(d[0].background, 0b11000001);  // E, S, SE
  EXPECT_EQ(d[2].foreground, 0b01000001);  // S, E (D0 turned by 180°)
  for (const auto& e : l) {
    EXPECT_EQ(e.Rotated(8).foreground, e.foreground);
    EXPECT_EQ(e.foreground & e.background, 0);
  }
  // Code of a pixel whose only neighbours are E and S.
  const cv::Mat m = FromPicture({"...", ".##", ".#."});
  EXPECT_EQ(NeighbourhoodCode(m.ptr<uint8_t>(1) + 1, static_cast<int>(m.step)), 0b01000001);
}

TEST(Thinning, ThreePixelBarBecomesOneLineOfTheSameExtent) {
  // Bars 3 px thick from x = 5 to 44: horizontal, vertical (transposed) and diagonal.
  cv::Mat bar(15, 50, CV_8UC1, cv::Scalar(0));
  bar(cv::Rect(5, 6, 40, 3)).setTo(255);
  for (const bool vertical : {false, true}) {
    const cv::Mat input = vertical ? cv::Mat(bar.t()) : bar;
    const cv::Mat thin = ThinEdges(input, ThinningOptions());
    const cv::Mat along = vertical ? cv::Mat(thin.t()) : thin;
    // One pixel per column over the bar's length, within a pixel of its ends (the
    // corners of the bar are eroded by at most one pixel), and only inside the bar.
    for (int x = 0; x < 50; ++x) {
      const int count = cv::countNonZero(along.col(x));
      if (x >= 6 && x <= 43) {
        EXPECT_EQ(count, 1) << "column " << x;
      }
      if (x < 5 || x > 44) {
        EXPECT_EQ(count, 0) << "column " << x;
      }
    }
    EXPECT_EQ(cv::countNonZero(along.rowRange(0, 6)) + cv::countNonZero(along.rowRange(9, 15)), 0);
    EXPECT_EQ(Components8(thin), 1);
    ExpectStable(thin);
  }
  // Diagonal: a thick 45° line; its thinned form must be one 8-connected 1-px curve.
  cv::Mat diagonal(60, 60, CV_8UC1, cv::Scalar(0));
  cv::line(diagonal, {8, 8}, {50, 50}, 255, 3, cv::LINE_8);
  const cv::Mat thin = ThinEdges(diagonal, ThinningOptions());
  EXPECT_EQ(Components8(thin), 1);
  ExpectStable(thin);
  // A thinned 45° line has one pixel per row and per column over its interior.
  for (int k = 10; k <= 48; ++k) {
    EXPECT_EQ(cv::countNonZero(thin.row(k)), 1) << "row " << k;
    EXPECT_EQ(cv::countNonZero(thin.col(k)), 1) << "column " << k;
  }
}

TEST(Thinning, LCornerStaysOneConnectedCorner) {
  cv::Mat image(40, 40, CV_8UC1, cv::Scalar(0));
  image(cv::Rect(5, 5, 3, 30)).setTo(255);   // vertical arm, x 5..7, y 5..34
  image(cv::Rect(5, 32, 30, 3)).setTo(255);  // horizontal arm, y 32..34, x 5..34
  const cv::Mat thin = ThinEdges(image, ThinningOptions());
  EXPECT_EQ(Components8(thin), 1);
  ExpectStable(thin);
  // Both arms keep their extent within a pixel: the top of the vertical arm and the
  // right end of the horizontal arm.
  cv::Rect box = cv::boundingRect(thin);
  EXPECT_LE(box.y, 6);
  EXPECT_GE(box.x + box.width - 1, 33);
  // Thin: one pixel per row along the vertical arm and per column along the horizontal.
  for (int y = 7; y <= 30; ++y) EXPECT_EQ(cv::countNonZero(thin.row(y)), 1) << "row " << y;
  for (int x = 9; x <= 33; ++x) EXPECT_EQ(cv::countNonZero(thin.col(x)), 1) << "col " << x;
}

TEST(Thinning, StaircaseLosesItsRedundantPixelsAndStaysConnected) {
  // A 4-connected staircase: every step has one redundant pixel (the corner of the
  // step, whose W and S neighbours touch diagonally). Golay L alone keeps them.
  const cv::Mat stairs = FromPicture({
      "##......",
      ".##.....",
      "..##....",
      "...##...",
      "....##..",
      ".....##.",
  });
  ThinningOptions only_l;
  only_l.remove_staircase = false;
  EXPECT_EQ(cv::countNonZero(ThinEdges(stairs, only_l)), cv::countNonZero(stairs));

  const cv::Mat thin = ThinEdges(stairs, ThinningOptions());
  EXPECT_EQ(Components8(thin), 1);
  ExpectStable(thin);
  // What remains is the diagonal plus the two end pixels: 6 steps of one pixel, and no
  // two pixels 4-adjacent in a right-angled corner.
  EXPECT_LE(cv::countNonZero(thin), 8);
  EXPECT_GE(cv::countNonZero(thin), 6);
  // The ends stay: the top-left and bottom-right pixels' rows and columns are covered.
  const cv::Rect box = cv::boundingRect(thin);
  EXPECT_LE(box.x, 1);
  EXPECT_GE(box.x + box.width - 1, 5);
  EXPECT_EQ(box.y, 0);
  EXPECT_EQ(box.y + box.height - 1, 5);
}

TEST(Thinning, ThinCurvesAreUnchanged) {
  cv::Mat single(9, 9, CV_8UC1, cv::Scalar(0));
  single.at<uint8_t>(4, 4) = 255;
  EXPECT_EQ(cv::countNonZero(ThinEdges(single, ThinningOptions()) != single), 0);

  // 8-connected one-pixel lines at several angles, including the image border.
  for (const double angle_deg : {0.0, 17.0, 45.0, 63.0, 90.0, 131.0}) {
    cv::Mat line(64, 64, CV_8UC1, cv::Scalar(0));
    const double a = angle_deg * CV_PI / 180.0;
    const cv::Point c(32, 32);
    const cv::Point d(static_cast<int>(std::lround(28 * std::cos(a))),
                      static_cast<int>(std::lround(28 * std::sin(a))));
    cv::line(line, c - d, c + d, 255, 1, cv::LINE_8);
    const cv::Mat thin = ThinEdges(line, ThinningOptions());
    EXPECT_EQ(cv::countNonZero(thin != line), 0) << angle_deg << " deg";
  }
  cv::Mat border(10, 10, CV_8UC1, cv::Scalar(0));
  border.row(0).setTo(255);
  EXPECT_EQ(cv::countNonZero(ThinEdges(border, ThinningOptions()) != border), 0);
}

TEST(Thinning, RandomBlobsKeepTheirComponents) {
  constexpr unsigned kSeed = 20261214;
  std::mt19937 rng(kSeed);
  std::uniform_int_distribution<int> pos(5, 94), radius(2, 9), count(3, 12);
  for (int trial = 0; trial < 30; ++trial) {
    cv::Mat blobs(100, 100, CV_8UC1, cv::Scalar(0));
    const int n = count(rng);
    for (int k = 0; k < n; ++k) {
      const cv::Point c(pos(rng), pos(rng));
      cv::ellipse(blobs, c, cv::Size(radius(rng), radius(rng)), pos(rng) * 3.6, 0, 360, 255,
                  cv::FILLED);
    }
    // A few thin strokes as well, so thick and thin parts meet.
    cv::line(blobs, {pos(rng), pos(rng)}, {pos(rng), pos(rng)}, 255, 1 + trial % 3);
    const cv::Mat thin = ThinEdges(blobs, ThinningOptions());
    EXPECT_EQ(Components8(thin), Components8(blobs)) << "trial " << trial;
    EXPECT_EQ(cv::countNonZero(thin & ~blobs), 0) << "thinning only removes pixels";
    ExpectStable(thin);
  }
}

TEST(Thinning, RefusesNonBinaryType) {
  EXPECT_THROW(ThinEdges(cv::Mat(3, 3, CV_16UC1, cv::Scalar(0)), ThinningOptions()), Error);
  ThinningOptions bad;
  bad.max_rounds = 0;
  std::string error;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_NE(error.find("max_rounds"), std::string::npos);
}

}  // namespace
}  // namespace lineseg
