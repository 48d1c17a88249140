#include "segmenter/homogeneity/homogeneity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/integer_rounding.h"
#include "core/noise.h"
#include "core/option_checks.h"

namespace lineseg {

bool HomogeneityOptions::Check(std::string* error) const {
  LINESEG_OPTION_GE("homogeneity", weight_y, 0.0);
  LINESEG_OPTION_GE("homogeneity", weight_u, 0.0);
  LINESEG_OPTION_GE("homogeneity", weight_v, 0.0);
  LINESEG_OPTION_RULE("homogeneity", weight_y + weight_u + weight_v > 0,
                      "homogeneity.weight_y + weight_u + weight_v > 0");
  LINESEG_OPTION_GT("homogeneity", k, 0.0);
  LINESEG_OPTION_IN_OPEN_BELOW("homogeneity", sigma_scale, 0.0, 255.0);
  LINESEG_OPTION_IN("homogeneity", min_homogeneity, 0.0, k);
  LINESEG_OPTION_GE("homogeneity", min_pixels, 1);
  LINESEG_OPTION_IN("homogeneity", noise_factor, 0.0, 100.0);
  return true;
}

double WeightedSigma(const Eigen::Vector3d& variance, const HomogeneityOptions& o) {
  const double w = o.weight_y + o.weight_u + o.weight_v;
  return std::sqrt(std::max(
      0.0, (o.weight_y * variance[0] + o.weight_u * variance[1] + o.weight_v * variance[2]) / w));
}

double Homogeneity(double sigma_w, const HomogeneityOptions& o) {
  return o.k / (1.0 + sigma_w / o.sigma_scale);
}

double EffectiveSigmaScale(double sigma_n, const HomogeneityOptions& o) {
  if (o.noise_factor == 0) return o.sigma_scale;
  return std::hypot(o.sigma_scale, o.noise_factor * sigma_n);
}

namespace {

// Calls span(face, row, i_begin, i_end) for the pixels [i_begin, i_end) of every row of
// every bounded face. Each edge's crossing with the row y = j is computed from its
// endpoints in a canonical order (upper endpoint first), so the two faces of an edge see
// the same x and the spans of neighbouring faces tile the row with no gap or overlap.
// A half-edge going down (dy > 0) has its face on the -x side (the face is on the left in
// the mathematical sense), so it is the face's right boundary; going up, its left.
template <typename SpanFn>
void ForEachFaceSpan(const Arrangement& a, int num_bounded_faces, SpanFn&& span) {
  const int width = a.width(), height = a.height();
  std::vector<double> left, right;
  for (int fi = 0; fi < num_bounded_faces; ++fi) {
    const FaceId f(fi);
    const HalfEdgeId start = a.face(f).outer;
    double y_min = std::numeric_limits<double>::infinity(), y_max = -y_min;
    HalfEdgeId h = start;
    do {
      y_min = std::min(y_min, a.OriginPosition(h).y());
      y_max = std::max(y_max, a.OriginPosition(h).y());
      h = a.Next(h);
    } while (h != start);
    const int j0 = std::max(0, CeilToInt(y_min));
    const int j1 = std::min(height, CeilToInt(y_max));  // exclusive
    if (j1 <= j0) continue;
    left.assign(j1 - j0, std::numeric_limits<double>::quiet_NaN());
    right.assign(j1 - j0, std::numeric_limits<double>::quiet_NaN());
    h = start;
    do {
      const Vec2& p = a.OriginPosition(h);
      const Vec2& q = a.DestPosition(h);
      if (p.y() != q.y()) {
        const bool down = q.y() > p.y();
        const Vec2& top = down ? p : q;
        const Vec2& bottom = down ? q : p;
        const double slope = (bottom.x() - top.x()) / (bottom.y() - top.y());
        std::vector<double>& side = down ? right : left;
        const int r0 = std::max(j0, CeilToInt(top.y()));
        const int r1 = std::min(j1, CeilToInt(bottom.y()));
        for (int j = r0; j < r1; ++j) side[j - j0] = top.x() + (j - top.y()) * slope;
      }
      h = a.Next(h);
    } while (h != start);
    for (int j = j0; j < j1; ++j) {
      const double xl = left[j - j0], xr = right[j - j0];
      if (std::isnan(xl) || std::isnan(xr)) continue;
      const int i0 = std::max(0, CeilToInt(xl));
      const int i1 = std::min(width, CeilToInt(xr));
      if (i1 > i0) span(fi, j, i0, i1);
    }
  }
}

}  // namespace

cv::Mat RasterizeFaces(const Arrangement& arrangement, int num_bounded_faces) {
  cv::Mat labels(arrangement.height(), arrangement.width(), CV_32S, cv::Scalar(-1));
  ForEachFaceSpan(arrangement, num_bounded_faces, [&](int f, int j, int i0, int i1) {
    int32_t* row = labels.ptr<int32_t>(j);
    for (int i = i0; i < i1; ++i) row[i] = f;
  });
  return labels;
}

HomogeneityResult TestHomogeneity(const Arrangement& arrangement,
                                  const std::vector<ConvexPolygon>& polygons,
                                  const cv::Mat& yuv, const HomogeneityOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (yuv.type() != CV_8UC3 || yuv.cols != arrangement.width() ||
      yuv.rows != arrangement.height()) {
    std::ostringstream e;
    e << "TestHomogeneity: expected a CV_8UC3 YUV image of " << arrangement.width() << "x"
      << arrangement.height() << ", got type " << yuv.type() << " of " << yuv.cols << "x"
      << yuv.rows;
    throw Error(e.str());
  }
  const int n = static_cast<int>(polygons.size());
  HomogeneityResult result;
  result.labels.create(arrangement.height(), arrangement.width(), CV_32S);
  result.labels.setTo(cv::Scalar(-1));
  // Exact integer sums: 255^2 * 2^31 pixels still fits in int64.
  struct Sums {
    int64_t n = 0, s[3] = {0, 0, 0}, ss[3] = {0, 0, 0};
  };
  std::vector<Sums> sums(n);
  ForEachFaceSpan(arrangement, n, [&](int f, int j, int i0, int i1) {
    int32_t* label_row = result.labels.ptr<int32_t>(j);
    const uint8_t* px = yuv.ptr<uint8_t>(j) + 3 * i0;
    Sums& s = sums[f];
    int64_t s0 = 0, s1 = 0, s2 = 0, q0 = 0, q1 = 0, q2 = 0;
    for (int i = i0; i < i1; ++i, px += 3) {
      label_row[i] = f;
      const int64_t y = px[0], u = px[1], v = px[2];
      s0 += y, s1 += u, s2 += v;
      q0 += y * y, q1 += u * u, q2 += v * v;
    }
    s.n += i1 - i0;
    s.s[0] += s0, s.s[1] += s1, s.s[2] += s2;
    s.ss[0] += q0, s.ss[1] += q1, s.ss[2] += q2;
  });
  result.stats.resize(n);
  HomogeneityOptions effective = options;
  if (options.noise_factor > 0) {
    effective.sigma_scale = EffectiveSigmaScale(EstimateNoiseSigma(yuv), options);
  }
  result.sigma_scale = effective.sigma_scale;
  for (int f = 0; f < n; ++f) {
    FaceStats& st = result.stats[f];
    const Sums& s = sums[f];
    st.count = s.n;
    if (s.n == 0) {
      st.too_small = true;
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      st.sum[c] = static_cast<double>(s.s[c]);
      st.mean[c] = static_cast<double>(s.s[c]) / s.n;
      // n^2 var = n ss - s^2, exact in 128-bit integers before the division.
      const __int128 n2var_exact = static_cast<__int128>(s.n) * s.ss[c] -
                                   static_cast<__int128>(s.s[c]) * s.s[c];
      const double n2var = static_cast<double>(n2var_exact);
      st.variance[c] = n2var / (static_cast<double>(s.n) * s.n);
    }
    st.sigma_w = WeightedSigma(st.variance, effective);
    st.homogeneity = Homogeneity(st.sigma_w, effective);
    st.too_small = st.count < options.min_pixels;
    st.kept = !st.too_small && st.homogeneity >= options.min_homogeneity;
    result.num_kept += st.kept;
  }
  return result;
}

}  // namespace lineseg
