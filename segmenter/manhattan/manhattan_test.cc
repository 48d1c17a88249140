#include "segmenter/manhattan/manhattan.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "core/error.h"

namespace lineseg {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

Mat3 Rotation(double yaw_deg, double pitch_deg, double roll_deg) {
  const double d = M_PI / 180.0;
  return (Eigen::AngleAxisd(yaw_deg * d, Vec3::UnitY()) *
          Eigen::AngleAxisd(pitch_deg * d, Vec3::UnitX()) *
          Eigen::AngleAxisd(roll_deg * d, Vec3::UnitZ()))
      .toRotationMatrix();
}

struct Synthetic {
  std::vector<LineSegment> segments;
  std::vector<int> truth;  // direction column of R, -1 outlier
};

// Segments of 3D lines along the columns of `r` (camera frame) seen by `k` in a 640x480
// image: `per_direction` each, endpoint noise of `noise_px` (Gaussian, perpendicular to the
// segment), plus `outliers` random segments.
Synthetic MakeSegments(const Mat3& r, const Mat3& k, int per_direction, double noise_px,
                       int outliers, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-4, 4), uy(-3, 3), uz(2, 12), ut(0.3, 2.0);
  std::uniform_real_distribution<double> px(0, 639), py(0, 479), angle(0, M_PI),
      len(20, 120);
  std::normal_distribution<double> noise(0, noise_px);
  auto project = [&k](const Vec3& p) {
    const Vec3 v = k * p;
    return Vec2(v.x() / v.z(), v.y() / v.z());
  };
  auto inside = [](const Vec2& p) {
    return p.x() >= 0 && p.x() <= 639 && p.y() >= 0 && p.y() <= 479;
  };
  Synthetic s;
  for (int j = 0; j < 3; ++j) {
    int made = 0;
    for (int attempt = 0; made < per_direction && attempt < 100000; ++attempt) {
      const Vec3 centre(ux(rng), uy(rng), uz(rng));
      const double t = ut(rng);
      const Vec3 a = centre - t * r.col(j), b = centre + t * r.col(j);
      if (a.z() < 0.5 || b.z() < 0.5) continue;
      Vec2 p = project(a), q = project(b);
      if (!inside(p) || !inside(q) || (q - p).norm() < 20) continue;
      const Vec2 dir = (q - p).normalized(), normal(-dir.y(), dir.x());
      p += noise(rng) * normal;
      q += noise(rng) * normal;
      s.segments.push_back({p, q});
      s.truth.push_back(j);
      ++made;
    }
  }
  for (int i = 0; i < outliers; ++i) {
    const Vec2 c(px(rng), py(rng));
    const double a = angle(rng), l = len(rng);
    const Vec2 d(std::cos(a), std::sin(a));
    s.segments.push_back({c - 0.5 * l * d, c + 0.5 * l * d});
    s.truth.push_back(-1);
  }
  return s;
}

Mat3 YorkK() {
  Mat3 k;
  k << 674.918, 0, 306.551, 0, 674.918, 250.454, 0, 0, 1;
  return k;
}

ManhattanOptions WithCamera(const Mat3& k) {
  ManhattanOptions o;
  o.fx = k(0, 0);
  o.fy = k(1, 1);
  o.cx = k(0, 2);
  o.cy = k(1, 2);
  return o;
}

// Largest over the true directions of the angle to the nearest estimated one.
double WorstError(const ManhattanFrame& frame, const Mat3& r) {
  double worst = 0;
  for (int j = 0; j < 3; ++j) {
    double best = 90;
    for (const Vec3& d : frame.directions) best = std::min(best, DirectionAngleDeg(d, r.col(j)));
    worst = std::max(worst, best);
  }
  return worst;
}

TEST(Manhattan, RecoversKnownRotationsWithNoiseAndOutliers) {
  const Mat3 k = YorkK();
  const double angles[][3] = {{0, 0, 0},   {20, -10, 3},  {-35, 15, -5},
                              {44, 5, 10}, {-10, -25, 0}, {60, 20, -8}};
  uint32_t seed = 1;
  for (const auto& a : angles) {
    const Mat3 r = Rotation(a[0], a[1], a[2]);
    const Synthetic s = MakeSegments(r, k, 30, 0.5, 30, seed++);
    const ManhattanResult m = EstimateManhattanFrame(s.segments, 640, 480, WithCamera(k));
    ASSERT_TRUE(m.frame.has_value()) << m.warning;
    EXPECT_LT(WorstError(*m.frame, r), 0.5) << "yaw " << a[0] << " pitch " << a[1];
    EXPECT_EQ(m.frame->focal_source, "given");
    // Orthonormal, right-handed in the documented order.
    const ManhattanFrame& f = *m.frame;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(f.directions[i].norm(), 1.0, 1e-9);
      for (int j = i + 1; j < 3; ++j) EXPECT_NEAR(f.directions[i].dot(f.directions[j]), 0, 1e-9);
    }
    EXPECT_NEAR(f.directions[0].cross(f.directions[1]).dot(f.directions[2]), 1.0, 1e-9);
  }
}

TEST(Manhattan, AssignsSegmentsToTheirDirections) {
  const Mat3 k = YorkK();
  const Mat3 r = Rotation(25, -8, 2);
  const Synthetic s = MakeSegments(r, k, 40, 0.5, 40, 11);
  const ManhattanResult m = EstimateManhattanFrame(s.segments, 640, 480, WithCamera(k));
  ASSERT_TRUE(m.frame.has_value());
  ASSERT_EQ(m.segment_direction.size(), s.segments.size());
  // Which estimated direction is each true column.
  int column_of[3];
  for (int j = 0; j < 3; ++j) {
    column_of[j] = 0;
    for (int c = 1; c < 3; ++c)
      if (DirectionAngleDeg(m.frame->directions[c], r.col(j)) <
          DirectionAngleDeg(m.frame->directions[column_of[j]], r.col(j)))
        column_of[j] = c;
  }
  int inliers = 0, right = 0, outliers = 0, outliers_assigned = 0;
  for (size_t i = 0; i < s.segments.size(); ++i) {
    if (s.truth[i] >= 0) {
      ++inliers;
      right += m.segment_direction[i] == column_of[s.truth[i]];
    } else {
      ++outliers;
      outliers_assigned += m.segment_direction[i] >= 0;
    }
  }
  EXPECT_GE(right, 0.95 * inliers);
  // A random segment points at one of three vanishing points within 2 degrees by chance
  // with probability about 3 * 4 / 180; allow a generous 25%.
  EXPECT_LE(outliers_assigned, 0.25 * outliers);
  int counted = 0;
  for (int n : m.frame->segments_per_direction) counted += n;
  int assigned = 0;
  for (int d : m.segment_direction) assigned += d >= 0;
  EXPECT_EQ(counted, assigned);
}

TEST(Manhattan, OrderSignsImagePointsAndHorizon) {
  const Mat3 k = YorkK();
  // Camera looking slightly down a corridor: world y (down) stays near camera y.
  const Mat3 r = Rotation(15, -10, 4);
  const Synthetic s = MakeSegments(r, k, 30, 0.3, 0, 5);
  const ManhattanResult m = EstimateManhattanFrame(s.segments, 640, 480, WithCamera(k));
  ASSERT_TRUE(m.frame.has_value());
  const ManhattanFrame& f = *m.frame;
  EXPECT_LT(DirectionAngleDeg(f.directions[0], r.col(1)), 0.5);  // vertical first
  EXPECT_GT(f.directions[0].y(), 0);                              // pointing down
  EXPECT_GT(f.directions[1].z(), 0);                              // depth forward
  for (int j = 0; j < 3; ++j) {
    ASSERT_TRUE(f.image_points[j].has_value());
    const Vec3 v = k * f.directions[j];
    EXPECT_NEAR(f.image_points[j]->x(), v.x() / v.z(), 1e-6);
  }
  // The horizon passes through the vanishing points of both horizontal directions.
  ASSERT_TRUE(f.horizon.has_value());
  const Vec3 h = *f.horizon;
  EXPECT_NEAR(h.head<2>().norm(), 1.0, 1e-12);
  for (int j = 1; j < 3; ++j) {
    const Vec2 p = *f.image_points[j];
    EXPECT_NEAR(h.x() * p.x() + h.y() * p.y() + h.z(), 0.0, 1e-6);
  }
}

TEST(Manhattan, ImagePointAtInfinityIsNull) {
  const Mat3 k = YorkK();
  // Noise-free, so that the estimate is exact to rounding.
  const Synthetic s = MakeSegments(Mat3::Identity(), k, 30, 0.0, 0, 9);
  const ManhattanResult m = EstimateManhattanFrame(s.segments, 640, 480, WithCamera(k));
  ASSERT_TRUE(m.frame.has_value());
  // Looking straight along z: vertical and horizontal vanishing points at infinity.
  EXPECT_FALSE(m.frame->image_points[0].has_value());
  EXPECT_TRUE(m.frame->image_points[1].has_value());
  EXPECT_FALSE(m.frame->image_points[2].has_value());
  EXPECT_NEAR(m.frame->image_points[1]->x(), 306.551, 2.0);
}

TEST(Manhattan, EstimatesTheFocalLengthFromThreeFiniteVanishingPoints) {
  const Mat3 k = YorkK();
  const Mat3 r = Rotation(35, -20, 5);  // all three vanishing points finite
  const Synthetic s = MakeSegments(r, k, 40, 0.3, 10, 21);
  ManhattanOptions o;
  o.cx = k(0, 2);
  o.cy = k(1, 2);
  o.fallback_fov_deg = 75;  // a wrong guess: f = 417 instead of 675
  const ManhattanResult m = EstimateManhattanFrame(s.segments, 640, 480, o);
  ASSERT_TRUE(m.frame.has_value());
  EXPECT_EQ(m.frame->focal_source, "estimated") << m.warning;
  EXPECT_NEAR(m.frame->K(0, 0), 674.918, 0.03 * 674.918);
  EXPECT_LT(WorstError(*m.frame, r), 1.5);
}

TEST(Manhattan, FocalIsNotObservableLookingDownTheCorridor) {
  const Mat3 k = YorkK();
  const Synthetic s = MakeSegments(Mat3::Identity(), k, 30, 0.3, 0, 23);
  ManhattanOptions o;  // unknown intrinsics
  const ManhattanResult m = EstimateManhattanFrame(s.segments, 640, 480, o);
  ASSERT_TRUE(m.frame.has_value());
  EXPECT_EQ(m.frame->focal_source, "fallback");
  EXPECT_NE(m.warning.find("not observable"), std::string::npos) << m.warning;
  EXPECT_NEAR(m.frame->K(0, 0), 320.0 / std::tan(30 * M_PI / 180), 1e-9);
  EXPECT_NEAR(m.frame->K(0, 2), 319.5, 1e-12);
}

TEST(Manhattan, TooFewSegmentsGiveNoFrameAndAWarning) {
  std::vector<LineSegment> few = {{Vec2(0, 0), Vec2(100, 0)}, {Vec2(0, 10), Vec2(100, 12)},
                                  {Vec2(5, 5), Vec2(8, 300)}};
  const ManhattanResult m = EstimateManhattanFrame(few, 640, 480, ManhattanOptions{});
  EXPECT_FALSE(m.frame.has_value());
  EXPECT_NE(m.warning.find("only 3 segments"), std::string::npos) << m.warning;
  ASSERT_EQ(m.segment_direction.size(), 3u);
  for (int d : m.segment_direction) EXPECT_EQ(d, -1);
  const ManhattanResult none = EstimateManhattanFrame({}, 640, 480, ManhattanOptions{});
  EXPECT_FALSE(none.frame.has_value());
}

TEST(Manhattan, RefusesBadIntrinsicsByName) {
  std::string error;
  ManhattanOptions o;
  o.fx = -500;
  o.fy = 500;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("fx"), std::string::npos) << error;
  o.fx = 500;
  o.fy = 0;
  EXPECT_FALSE(o.Check(&error));
  o.fy = 500;
  EXPECT_TRUE(o.Check(&error)) << error;
  o.cx = 5000;
  o.cy = 240;
  try {
    o.CheckAgainstImage(640, 480);
    ADD_FAILURE() << "a principal point 4000 px outside the image was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("manhattan.cx = 5000"), std::string::npos) << e.what();
  }
  o.cx = 320;
  o.cy = -600;
  EXPECT_THROW(o.CheckAgainstImage(640, 480), Error);
  o.cy = -100;  // off the image but within one height: accepted (shifted lenses)
  EXPECT_NO_THROW(o.CheckAgainstImage(640, 480));
  ManhattanOptions bad;
  bad.inlier_angle_deg = 0;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_NE(error.find("inlier_angle_deg"), std::string::npos) << error;
}

}  // namespace
}  // namespace lineseg
