// RasterizeMultiPolygon (declared in core/polygon_ops.h): plain scanlines, no Clipper, so
// it is part of lineseg_core_base and the segmenter library.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "core/polygon_ops.h"

namespace lineseg {

void RasterizeMultiPolygon(const MultiPolygon& mp, int label, cv::Mat* image) {
  // Scanline fill at pixel centres: row j samples the line y = j. An edge (a, b) crosses it
  // when min(ya, yb) <= j < max(ya, yb) (half-open, so a vertex exactly on the line is
  // counted once), and pixel i is inside when its centre x = i lies in [x_in, x_out) of a
  // crossing pair under the even-odd rule (holes never overlap their outer ring). This is
  // the sampling rule of OpenGL rasterization, so masks rendered by GL agree with it.
  const int type = image->type();
  if (type != CV_16U && type != CV_32S) {
    throw std::invalid_argument("RasterizeMultiPolygon: image must be CV_16U or CV_32S");
  }
  std::vector<double> xs;
  for (const Polygon& poly : mp) {
    double y_min = std::numeric_limits<double>::infinity(), y_max = -y_min;
    for (const Vec2& p : poly.outer) {
      y_min = std::min(y_min, p.y());
      y_max = std::max(y_max, p.y());
    }
    const int j0 = std::max(0, static_cast<int>(std::ceil(y_min)));
    const int j1 = std::min(image->rows - 1, static_cast<int>(std::ceil(y_max)) - 1);
    for (int j = j0; j <= j1; ++j) {
      xs.clear();
      auto crossings = [&](const Ring& ring) {
        const size_t n = ring.size();
        for (size_t k = 0; k < n; ++k) {
          const Vec2& a = ring[k];
          const Vec2& b = ring[(k + 1) % n];
          if ((a.y() <= j && j < b.y()) || (b.y() <= j && j < a.y())) {
            xs.push_back(a.x() + (j - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
          }
        }
      };
      crossings(poly.outer);
      for (const Ring& h : poly.holes) crossings(h);
      std::sort(xs.begin(), xs.end());
      for (size_t k = 0; k + 1 < xs.size(); k += 2) {
        const int i0 = std::max(0, static_cast<int>(std::ceil(xs[k])));
        const int i1 = std::min(image->cols - 1, static_cast<int>(std::ceil(xs[k + 1])) - 1);
        if (type == CV_16U) {
          uint16_t* row = image->ptr<uint16_t>(j);
          for (int i = i0; i <= i1; ++i) row[i] = static_cast<uint16_t>(label);
        } else {
          int32_t* row = image->ptr<int32_t>(j);
          for (int i = i0; i <= i1; ++i) row[i] = label;
        }
      }
    }
  }
}

}  // namespace lineseg
