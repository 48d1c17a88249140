#include "segmenter/evidence/evidence.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/integer_rounding.h"
#include "core/option_checks.h"

namespace lineseg {

bool EdgeStepOptions::Check(std::string* error) const {
  // Read and written as merge.step_offset_px / merge.step_spacing_px (options_io.cc).
  LINESEG_OPTION_IN("merge.step", offset_px, 0.5, 50.0);
  LINESEG_OPTION_IN("merge.step", spacing_px, 0.25, 50.0);
  return true;
}

std::vector<EdgeStep> MeasureEdgeSteps(const Arrangement& a, const cv::Mat& yuv,
                                       const EdgeStepOptions& options, double noise_sigma) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (yuv.type() != CV_8UC3 || yuv.cols != a.width() || yuv.rows != a.height()) {
    std::ostringstream e;
    e << "MeasureEdgeSteps: expected a CV_8UC3 YUV image of " << a.width() << "x" << a.height()
      << ", got type " << yuv.type() << " of " << yuv.cols << "x" << yuv.rows;
    throw Error(e.str());
  }
  const int width = yuv.cols, height = yuv.rows;
  std::vector<EdgeStep> steps(a.NumEdges());
  for (int e = 0; e < a.NumEdges(); ++e) {
    const HalfEdgeId h(2 * e);
    const Vec2& p = a.OriginPosition(h);
    const Vec2& q = a.DestPosition(h);
    const Vec2 pq = q - p;
    const double length = pq.norm();
    if (!(length > 0)) continue;
    const Vec2 t = pq / length;
    const Vec2 offset = options.offset_px * Vec2(-t.y(), t.x());
    const int m = std::max(1, static_cast<int>(std::lround(length / options.spacing_px)));
    int64_t sum[3] = {0, 0, 0};
    int valid = 0;
    // Every sample point lies in the hull of the ends moved by +-reach * offset; when that
    // hull is inside the image by a margin far above the rounding of the sample points, no
    // sample point can leave it, and the bounds test is skipped (the same pixels either way).
    const double reach = options.detrend ? 3.0 : 1.0;
    const double ox = std::abs(reach * offset.x()), oy = std::abs(reach * offset.y());
    constexpr double kMargin = 1e-6;  // px
    const bool inside = std::min(p.x(), q.x()) - ox > -0.5 + kMargin &&
                        std::max(p.x(), q.x()) + ox < width - 0.5 - kMargin &&
                        std::min(p.y(), q.y()) - oy > -0.5 + kMargin &&
                        std::max(p.y(), q.y()) + oy < height - 0.5 - kMargin;
    // The pixel whose square holds c + k * offset; false outside the image.
    // Pixel (x, y) covers [x - 0.5, x + 0.5) x [y - 0.5, y + 0.5) (core/geometry.h).
    const auto pixel = [&](const Vec2& c, double k, const uint8_t** out) {
      const int x = FloorToInt(c.x() + k * offset.x() + 0.5);
      const int y = FloorToInt(c.y() + k * offset.y() + 0.5);
      if (!inside && (x < 0 || y < 0 || x >= width || y >= height)) return false;
      *out = yuv.ptr<uint8_t>(y) + 3 * x;
      return true;
    };
    for (int i = 0; i < m; ++i) {
      const Vec2 c = p + ((i + 0.5) / m) * pq;
      const uint8_t *l = nullptr, *r = nullptr, *ll = nullptr, *rr = nullptr;
      if (!pixel(c, 1, &l) || !pixel(c, -1, &r)) continue;
      if (options.detrend) {
        if (!pixel(c, 3, &ll) || !pixel(c, -3, &rr)) continue;
        // 2 s_i = 3 (l - r) - (ll - rr), in integers.
        for (int k = 0; k < 3; ++k) {
          sum[k] += 3 * (static_cast<int>(l[k]) - static_cast<int>(r[k])) -
                    (static_cast<int>(ll[k]) - static_cast<int>(rr[k]));
        }
      } else {
        for (int k = 0; k < 3; ++k) sum[k] += 2 * (static_cast<int>(l[k]) - static_cast<int>(r[k]));
      }
      ++valid;
    }
    steps[e].samples = valid;
    if (valid > 0) {
      steps[e].noise_sd = noise_sigma * std::sqrt((options.detrend ? 5.0 : 2.0) / valid);
      for (int k = 0; k < 3; ++k) steps[e].step[k] = static_cast<double>(sum[k]) / (2.0 * valid);
    }
  }
  return steps;
}

}  // namespace lineseg
