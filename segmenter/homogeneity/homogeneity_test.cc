#include "segmenter/homogeneity/homogeneity.h"

#include <gtest/gtest.h>

#include <random>

#include "core/error.h"

namespace lineseg {
namespace {

constexpr int kWidth = 97;  // odd sizes: no symmetry hides an off-by-one
constexpr int kHeight = 71;

std::vector<LineSegment> RandomLines(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-10, kWidth + 10), uy(-10, kHeight + 10);
  std::vector<LineSegment> lines;
  for (int i = 0; i < n; ++i) lines.push_back({Vec2(ux(rng), uy(rng)), Vec2(ux(rng), uy(rng))});
  return lines;
}

cv::Mat RandomYuv(unsigned seed) {
  cv::Mat yuv(kHeight, kWidth, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(yuv, cv::RNG::UNIFORM, 0, 256);
  return yuv;
}

// Strictly inside a convex ring with positive area (every edge has the point on its left).
bool StrictlyInside(const Vec2& p, const Ring& ring) {
  for (size_t k = 0; k < ring.size(); ++k) {
    const Vec2& a = ring[k];
    const Vec2& b = ring[(k + 1) % ring.size()];
    if ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x() <= 0) return false;
  }
  return true;
}

TEST(Homogeneity, StatisticsEqualABruteForcePerFaceComputation) {
  // Random lines through random real points: no pixel centre lies on an edge (probability
  // 1), so "strictly inside the face polygon" decides every pixel's face without ties.
  constexpr unsigned kSeed = 31;
  Arrangement a = BuildArrangement(RandomLines(kSeed, 25), kWidth, kHeight, {});
  const std::vector<ConvexPolygon> faces = BuildFaces(&a);
  std::string error;
  ASSERT_TRUE(Validate(a, &error)) << error;
  const cv::Mat yuv = RandomYuv(kSeed);
  HomogeneityOptions options;
  const HomogeneityResult result = TestHomogeneity(a, faces, yuv, options);
  ASSERT_EQ(result.stats.size(), faces.size());
  int64_t total = 0;
  for (size_t f = 0; f < faces.size(); ++f) {
    int64_t n = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
    for (int j = 0; j < kHeight; ++j) {
      for (int i = 0; i < kWidth; ++i) {
        if (!StrictlyInside(Vec2(i, j), faces[f].ring)) continue;
        ++n;
        EXPECT_EQ(result.labels.at<int32_t>(j, i), static_cast<int32_t>(f));
        const cv::Vec3b px = yuv.at<cv::Vec3b>(j, i);
        for (int c = 0; c < 3; ++c) sum[c] += px[c], sq[c] += double(px[c]) * px[c];
      }
    }
    total += n;
    const FaceStats& st = result.stats[f];
    ASSERT_EQ(st.count, n) << "face " << f;
    if (n == 0) continue;
    for (int c = 0; c < 3; ++c) {
      const double mean = sum[c] / n;
      EXPECT_NEAR(st.mean[c], mean, 1e-9);
      // Two-pass-free reference: E[x^2] - E[x]^2 in doubles is exact to ~1e-9 here.
      EXPECT_NEAR(st.variance[c], sq[c] / n - mean * mean, 1e-6);
    }
    EXPECT_NEAR(st.sigma_w, WeightedSigma(st.variance, options), 1e-12);
  }
  EXPECT_EQ(total, int64_t{kWidth} * kHeight);  // every pixel in exactly one face
}

TEST(Homogeneity, LabelImageTilesTheImageForDegenerateLines) {
  // Axis-aligned lines on pixel centres and boundaries, concurrent and border lines: the
  // half-open rule must still give every pixel exactly one face.
  const std::vector<LineSegment> lines = {
      {Vec2(10, 0), Vec2(10, 5)},          {Vec2(20.5, 0), Vec2(20.5, 5)},
      {Vec2(0, 30), Vec2(5, 30)},          {Vec2(0, 40.5), Vec2(5, 40.5)},
      {Vec2(10, 30), Vec2(20, 40)},        {Vec2(10, 30), Vec2(20, 25)},
      {Vec2(-0.5, 0), Vec2(-0.5, 10)},     {Vec2(0, -0.5), Vec2(96.5, 70.5)},
      {Vec2(96.5, 0), Vec2(-0.5, 70.5)}};
  Arrangement a = BuildArrangement(lines, kWidth, kHeight, {});
  const std::vector<ConvexPolygon> faces = BuildFaces(&a);
  std::string error;
  ASSERT_TRUE(Validate(a, &error)) << error;
  const cv::Mat labels = RasterizeFaces(a, static_cast<int>(faces.size()));
  std::vector<int64_t> count(faces.size(), 0);
  for (int j = 0; j < kHeight; ++j) {
    for (int i = 0; i < kWidth; ++i) {
      const int f = labels.at<int32_t>(j, i);
      ASSERT_GE(f, 0) << "pixel (" << i << ", " << j << ") in no face";
      ++count[f];
    }
  }
  // A pixel-centre-aligned vertical line x = 10 puts column 10 to its right.
  EXPECT_NE(labels.at<int32_t>(5, 9), labels.at<int32_t>(5, 10));
  EXPECT_EQ(labels.at<int32_t>(5, 10), labels.at<int32_t>(5, 11));
  // A face's pixel count is close to its area: within its perimeter (each boundary pixel
  // is gained or lost at most once per unit of boundary length).
  for (size_t f = 0; f < faces.size(); ++f) {
    double perimeter = 0;
    for (size_t k = 0; k < faces[f].ring.size(); ++k) {
      perimeter += (faces[f].ring[(k + 1) % faces[f].ring.size()] - faces[f].ring[k]).norm();
    }
    EXPECT_NEAR(static_cast<double>(count[f]), faces[f].area, perimeter + 4) << "face " << f;
  }
}

TEST(Homogeneity, HFollowsTheDocumentedFormula) {
  HomogeneityOptions o;
  o.k = 2.0;
  o.sigma_scale = 4.0;
  o.min_homogeneity = 1.0;
  EXPECT_DOUBLE_EQ(Homogeneity(0.0, o), 2.0);  // a constant face: H = k
  EXPECT_DOUBLE_EQ(Homogeneity(4.0, o), 1.0);  // sigma = sigma_0: H = k / 2
  // sigma_w = sqrt((1*9 + 1*0 + 2*36) / 4) = sqrt(81/4) = 4.5
  o.weight_v = 2.0;
  EXPECT_DOUBLE_EQ(WeightedSigma(Eigen::Vector3d(9, 0, 36), o), 4.5);
}

TEST(Homogeneity, NoiseAdaptiveScaleFollowsTheDocumentedFormula) {
  HomogeneityOptions o;
  EXPECT_EQ(EffectiveSigmaScale(12.0, o), 8.0);  // off by default: sigma_0 itself
  o.noise_factor = 0.5;
  EXPECT_DOUBLE_EQ(EffectiveSigmaScale(12.0, o), 10.0);  // sqrt(8^2 + 6^2)
  EXPECT_DOUBLE_EQ(EffectiveSigmaScale(0.0, o), 8.0);
  o.noise_factor = -1;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("homogeneity.noise_factor"), std::string::npos) << error;
}

TEST(Homogeneity, KeepsTheConstantHalfAndRejectsTheNoisyHalf) {
  Arrangement a = BuildArrangement({{Vec2(47.5, 0), Vec2(47.5, 70)}}, kWidth, kHeight, {});
  const std::vector<ConvexPolygon> faces = BuildFaces(&a);
  ASSERT_EQ(faces.size(), 2u);
  cv::Mat yuv(kHeight, kWidth, CV_8UC3, cv::Scalar(100, 128, 128));
  cv::Mat right = yuv(cv::Rect(48, 0, kWidth - 48, kHeight));
  cv::RNG rng(5);
  rng.fill(right, cv::RNG::UNIFORM, 0, 256);  // sigma ~ 74 levels per channel
  const HomogeneityResult r = TestHomogeneity(a, faces, yuv, HomogeneityOptions{});
  ASSERT_EQ(r.num_kept, 1);
  for (size_t f = 0; f < faces.size(); ++f) {
    const bool is_left = r.stats[f].mean[0] == 100.0 && r.stats[f].sigma_w == 0.0;
    EXPECT_EQ(r.stats[f].kept, is_left);
    EXPECT_EQ(r.stats[f].count, (is_left ? 48 : kWidth - 48) * kHeight);
  }
}

TEST(Homogeneity, RejectsBadInput) {
  Arrangement a = BuildArrangement({}, kWidth, kHeight, {});
  const std::vector<ConvexPolygon> faces = BuildFaces(&a);
  EXPECT_THROW(TestHomogeneity(a, faces, cv::Mat(kHeight, kWidth, CV_8UC1), {}), Error);
  EXPECT_THROW(TestHomogeneity(a, faces, cv::Mat(10, 10, CV_8UC3), {}), Error);
  HomogeneityOptions o;
  o.min_pixels = 0;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("min_pixels"), std::string::npos);
}

}  // namespace
}  // namespace lineseg
