#include "baselines/pixel_segmenters/meanshift.h"

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <queue>
#include <sstream>
#include <vector>

#include "core/disjoint_sets.h"
#include "core/error.h"

namespace lineseg {
namespace {

double ColourDistance(const cv::Vec3b& a, const cv::Vec3b& b) {
  const double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

// Step 4 of the header: merges regions smaller than min_px, smallest first, into the
// 4-adjacent region of nearest mean colour. `region_of_pixel` holds region ids 0..n-1.
void MergeSmallRegions(const cv::Mat& filtered, int min_px, std::vector<int>* region_of_pixel,
                       int num_regions) {
  const int w = filtered.cols, h = filtered.rows;
  std::vector<long> size(num_regions, 0);
  std::vector<Eigen::Vector3d> sum(num_regions, Eigen::Vector3d::Zero());
  std::vector<std::pair<int, int>> pairs;
  const std::vector<int>& r = *region_of_pixel;
  for (int y = 0; y < h; ++y) {
    const cv::Vec3b* row = filtered.ptr<cv::Vec3b>(y);
    for (int x = 0; x < w; ++x) {
      const int i = y * w + x;
      ++size[r[i]];
      sum[r[i]] += Eigen::Vector3d(row[x][0], row[x][1], row[x][2]);
      if (x + 1 < w && r[i + 1] != r[i]) pairs.emplace_back(r[i], r[i + 1]);
      if (y + 1 < h && r[i + w] != r[i]) pairs.emplace_back(r[i], r[i + w]);
    }
  }
  std::vector<std::vector<int>> adjacent(num_regions);
  for (const auto& [a, b] : pairs) {
    adjacent[a].push_back(b);
    adjacent[b].push_back(a);
  }
  for (std::vector<int>& list : adjacent) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }

  DisjointSets sets(num_regions);
  using Entry = std::pair<long, int>;  // (size, region), smallest first
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (int i = 0; i < num_regions; ++i)
    if (size[i] < min_px) queue.push({size[i], i});
  while (!queue.empty()) {
    const auto [s, i] = queue.top();
    queue.pop();
    if (sets.Find(i) != i || size[i] != s) continue;  // stale entry
    const Eigen::Vector3d mean = sum[i] / static_cast<double>(size[i]);
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity();
    for (const int n : adjacent[i]) {
      const int root = sets.Find(n);
      if (root == i) continue;
      const double d = (sum[root] / static_cast<double>(size[root]) - mean).norm();
      if (d < best_distance || (d == best_distance && root < best)) {
        best_distance = d;
        best = root;
      }
    }
    if (best < 0) continue;  // the only region of the image
    const int root = sets.Unite(i, best), other = root == i ? best : i;
    size[root] += size[other];
    sum[root] += sum[other];
    adjacent[root].insert(adjacent[root].end(), adjacent[other].begin(), adjacent[other].end());
    adjacent[other].clear();
    if (size[root] < min_px) queue.push({size[root], root});
  }
  for (int& id : *region_of_pixel) id = sets.Find(id);
}

}  // namespace

bool MeanShiftOptions::Check(std::string* error) const {
  std::ostringstream e;
  if (!(spatial_radius_px >= 1.0 && spatial_radius_px <= 100.0))
    e << "meanshift.spatial_radius_px = " << spatial_radius_px << " must be in [1, 100]";
  else if (!(colour_radius >= 1.0 && colour_radius <= 255.0))
    e << "meanshift.colour_radius = " << colour_radius << " must be in [1, 255]";
  else if (max_pyramid_level < 0 || max_pyramid_level > 4)
    e << "meanshift.max_pyramid_level = " << max_pyramid_level << " must be in [0, 4]";
  else if (max_iterations < 1 || max_iterations > 100)
    e << "meanshift.max_iterations = " << max_iterations << " must be in [1, 100]";
  else if (!(join_distance >= 0.0 && join_distance <= 255.0))
    e << "meanshift.join_distance = " << join_distance << " must be in [0, 255]";
  else if (min_region_px < 1)
    e << "meanshift.min_region_px = " << min_region_px << " must be >= 1";
  if (e.str().empty()) return true;
  if (error) *error = e.str();
  return false;
}

cv::Mat MeanShiftLabels(const cv::Mat& bgr, const MeanShiftOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw Error("meanshift: the input must be a non-empty 8-bit BGR image");
  cv::Mat luv, filtered;
  cv::cvtColor(bgr, luv, cv::COLOR_BGR2Luv);
  cv::pyrMeanShiftFiltering(
      luv, filtered, options.spatial_radius_px, options.colour_radius,
      options.max_pyramid_level,
      cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS,
                       options.max_iterations, 1.0));

  const int w = filtered.cols, h = filtered.rows;
  DisjointSets pixels(w * h);
  for (int y = 0; y < h; ++y) {
    const cv::Vec3b* row = filtered.ptr<cv::Vec3b>(y);
    const cv::Vec3b* below = y + 1 < h ? filtered.ptr<cv::Vec3b>(y + 1) : nullptr;
    for (int x = 0; x < w; ++x) {
      if (x + 1 < w && ColourDistance(row[x], row[x + 1]) <= options.join_distance)
        pixels.Unite(y * w + x, y * w + x + 1);
      if (below && ColourDistance(row[x], below[x]) <= options.join_distance)
        pixels.Unite(y * w + x, (y + 1) * w + x);
    }
  }
  // Region ids in raster order of first pixels (a set's root is its first pixel).
  std::vector<int> id_of_root(w * h, -1), region(w * h);
  int num_regions = 0;
  for (int i = 0; i < w * h; ++i) {
    const int root = pixels.Find(i);
    if (id_of_root[root] < 0) id_of_root[root] = num_regions++;
    region[i] = id_of_root[root];
  }
  MergeSmallRegions(filtered, options.min_region_px, &region, num_regions);

  cv::Mat labels(h, w, CV_32SC1);
  std::vector<int> final_id(num_regions, -1);
  int next = 0;
  for (int i = 0; i < w * h; ++i) {
    int& id = final_id[region[i]];
    if (id < 0) id = next++;
    labels.at<int>(i / w, i % w) = id;
  }
  return labels;
}

}  // namespace lineseg
