#include "baselines/pixel_segmenters/label_regions.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/disjoint_sets.h"
#include "core/error.h"

namespace lineseg {
namespace {

// Sides of a pixel, in clockwise order on screen (y down). Walking a side with the pixel on
// the right-hand side (screen sense) gives outer rings positive shoelace area:
//   side 0 top    walked +x, from corner (x-.5, y-.5)
//   side 1 right  walked +y, from corner (x+.5, y-.5)
//   side 2 bottom walked -x, from corner (x+.5, y+.5)
//   side 3 left   walked -y, from corner (x-.5, y+.5)
// kStep[s] is the walking direction of side s, which is also the offset to the pixel across
// side s + 1. The pixel across side s is at offset kStep[(s + 3) % 4].
constexpr int kStepX[4] = {1, 0, -1, 0};
constexpr int kStepY[4] = {0, 1, 0, -1};
// Start corner of side s, as an offset from the pixel centre plus (0.5, 0.5): a corner of
// the grid with integer coordinates (cx, cy) is the point (cx - 0.5, cy - 0.5).
constexpr int kCornerX[4] = {0, 1, 1, 0};
constexpr int kCornerY[4] = {0, 0, 1, 1};

// Dense ids 0..n-1 for the label values, in ascending order of value.
std::vector<int> RegionIds(const cv::Mat& labels, std::vector<int>* values) {
  const int n = labels.rows * labels.cols;
  const int* data = labels.ptr<int>(0);
  const auto [lo, hi] = std::minmax_element(data, data + n);
  std::vector<int> ids(n);
  const long range = static_cast<long>(*hi) - *lo + 1;
  if (range <= 4L * n + 1024) {
    // Dense labels (the usual case): a lookup table over the value range.
    std::vector<int> table(range, -1);
    for (int i = 0; i < n; ++i) table[data[i] - *lo] = 0;
    for (long v = 0; v < range; ++v) {
      if (table[v] < 0) continue;
      table[v] = static_cast<int>(values->size());
      values->push_back(static_cast<int>(v + *lo));
    }
    for (int i = 0; i < n; ++i) ids[i] = table[data[i] - *lo];
  } else {
    *values = std::vector<int>(data, data + n);
    std::sort(values->begin(), values->end());
    values->erase(std::unique(values->begin(), values->end()), values->end());
    for (int i = 0; i < n; ++i)
      ids[i] = static_cast<int>(std::lower_bound(values->begin(), values->end(), data[i]) -
                                values->begin());
  }
  return ids;
}

// Traces pixel-border rings over the id image (see the header and the side table above).
class RingTracer {
 public:
  RingTracer(const std::vector<int>& ids, int width, int height)
      : ids_(ids), w_(width), h_(height), visited_(ids.size(), 0) {}

  // True when side s of pixel (x, y) separates it from another region or the outside.
  bool IsBoundary(int x, int y, int s) const {
    const int nx = x + kStepX[(s + 3) % 4], ny = y + kStepY[(s + 3) % 4];
    if (nx < 0 || ny < 0 || nx >= w_ || ny >= h_) return true;
    return ids_[ny * w_ + nx] != ids_[y * w_ + x];
  }
  bool Visited(int x, int y, int s) const { return visited_[y * w_ + x] & (1 << s); }

  // The ring through side s of pixel (x, y), corners only. Walks with the region on the
  // right and, at a corner shared by two diagonal pixels of the region, turns right first
  // (stays with the current pixel), which is what separates 4-connected pieces.
  Ring Trace(int x0, int y0, int s0) {
    std::vector<int> cx, cy, dir;
    int x = x0, y = y0, s = s0;
    do {
      visited_[y * w_ + x] |= static_cast<uint8_t>(1 << s);
      cx.push_back(x + kCornerX[s]);
      cy.push_back(y + kCornerY[s]);
      dir.push_back(s);
      const int s_right = (s + 1) % 4;
      if (IsBoundary(x, y, s_right)) {  // turn right around the same pixel
        s = s_right;
        continue;
      }
      const int qx = x + kStepX[s], qy = y + kStepY[s];  // same region (side s+1 is open)
      if (IsBoundary(qx, qy, s)) {  // straight on
        x = qx;
        y = qy;
        continue;
      }
      // Turn left: the pixel diagonally ahead, across side s of q, is in the region too.
      x = qx + kStepX[(s + 3) % 4];
      y = qy + kStepY[(s + 3) % 4];
      s = (s + 3) % 4;
    } while (x != x0 || y != y0 || s != s0);

    Ring ring;
    const size_t n = dir.size();
    for (size_t i = 0; i < n; ++i) {
      if (dir[i] == dir[(i + n - 1) % n]) continue;  // collinear with the previous side
      ring.emplace_back(cx[i] - 0.5, cy[i] - 0.5);
    }
    return ring;
  }

 private:
  const std::vector<int>& ids_;
  int w_, h_;
  std::vector<uint8_t> visited_;  // bit s set: side s of the pixel belongs to a traced ring
};

}  // namespace

std::vector<Region> RegionsFromLabels(const cv::Mat& labels, const cv::Mat& yuv,
                                      std::vector<int>* label_values) {
  if (labels.empty() || labels.type() != CV_32SC1)
    throw Error("regions: the label image must be a non-empty CV_32SC1 image");
  if (!yuv.empty() && (yuv.type() != CV_8UC3 || yuv.size() != labels.size()))
    throw Error("regions: the YUV image must be CV_8UC3 of the label image's size " +
                std::to_string(labels.cols) + "x" + std::to_string(labels.rows));
  const cv::Mat lab = labels.isContinuous() ? labels : labels.clone();
  const int w = lab.cols, h = lab.rows;

  std::vector<int> values;
  const std::vector<int> ids = RegionIds(lab, &values);
  const int num_regions = static_cast<int>(values.size());
  std::vector<Region> regions(num_regions);
  std::vector<Eigen::Vector3d> sums(num_regions, Eigen::Vector3d::Zero());
  for (int r = 0; r < num_regions; ++r) regions[r].id = r;

  // Areas, colour sums, 4-connected pieces and adjacent pairs, in one raster pass.
  DisjointSets pieces(w * h);
  std::vector<std::pair<int, int>> adjacent;
  for (int y = 0; y < h; ++y) {
    const cv::Vec3b* row = yuv.empty() ? nullptr : yuv.ptr<cv::Vec3b>(y);
    for (int x = 0; x < w; ++x) {
      const int i = y * w + x, id = ids[i];
      ++regions[id].pixel_count;
      if (row) sums[id] += Eigen::Vector3d(row[x][0], row[x][1], row[x][2]);
      for (const int j : {x + 1 < w ? i + 1 : -1, y + 1 < h ? i + w : -1}) {
        if (j < 0) continue;
        if (ids[j] == id) pieces.Unite(i, j);
        else adjacent.emplace_back(std::min(id, ids[j]), std::max(id, ids[j]));
      }
    }
  }
  std::sort(adjacent.begin(), adjacent.end());
  adjacent.erase(std::unique(adjacent.begin(), adjacent.end()), adjacent.end());
  for (const auto& [a, b] : adjacent) {
    regions[a].neighbours.push_back(b);
    regions[b].neighbours.push_back(a);
  }
  for (int r = 0; r < num_regions; ++r) {
    std::sort(regions[r].neighbours.begin(), regions[r].neighbours.end());
    regions[r].area = static_cast<double>(regions[r].pixel_count);
    if (!yuv.empty()) regions[r].mean_yuv = sums[r] / static_cast<double>(regions[r].pixel_count);
  }

  // Outlines. The first ring met in raster order for a piece starts at the top side of the
  // piece's first pixel, so it is the outer ring; holes come later.
  RingTracer tracer(ids, w, h);
  std::vector<int> polygon_of_piece(w * h, -1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int s = 0; s < 4; ++s) {
        if (!tracer.IsBoundary(x, y, s) || tracer.Visited(x, y, s)) continue;
        const int i = y * w + x, piece = pieces.Find(i);
        MultiPolygon& outline = regions[ids[i]].polygons;
        Ring ring = tracer.Trace(x, y, s);
        if (SignedArea(ring) > 0) {
          if (polygon_of_piece[piece] >= 0)
            throw std::logic_error("regions: a 4-connected piece has two outer rings");
          polygon_of_piece[piece] = static_cast<int>(outline.size());
          outline.push_back(Polygon{std::move(ring), {}});
        } else {
          if (polygon_of_piece[piece] < 0)
            throw std::logic_error("regions: a hole was met before its outer ring");
          outline[polygon_of_piece[piece]].holes.push_back(std::move(ring));
        }
      }
    }
  }
  if (label_values) *label_values = std::move(values);
  return regions;
}

}  // namespace lineseg
