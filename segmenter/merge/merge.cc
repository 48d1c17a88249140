#include "segmenter/merge/merge.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <tuple>

#include "core/disjoint_sets.h"
#include "core/error.h"

namespace lineseg {

bool MergeOptions::Check(std::string* error) const {
  std::ostringstream e;
  if (!(weight_y >= 0 && weight_u >= 0 && weight_v >= 0) ||
      !(weight_y + weight_u + weight_v > 0)) {
    e << "merge.weight_y/weight_u/weight_v must be >= 0 and not all 0, got " << weight_y << ", "
      << weight_u << ", " << weight_v;
  } else if (!(max_colour_distance >= 0 && max_colour_distance <= 500)) {
    e << "merge.max_colour_distance must be in [0, 500] levels, got " << max_colour_distance;
  }
  if (e.str().empty()) return true;
  if (error) *error = e.str();
  return false;
}

double ColourDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const MergeOptions& o) {
  const Eigen::Vector3d d = a - b;
  return std::sqrt(o.weight_y * d[0] * d[0] + o.weight_u * d[1] * d[1] + o.weight_v * d[2] * d[2]);
}

MergeResult MergeFaces(const Arrangement& arrangement, const std::vector<FaceStats>& stats,
                       const MergeOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  const int n = static_cast<int>(stats.size());
  // Candidate edges: both faces bounded, kept and distinct; the edge unsupported.
  std::vector<std::tuple<double, int, int, int>> candidates;  // (D, edge, face a, face b)
  for (int e = 0; e < arrangement.NumEdges(); ++e) {
    const HalfEdgeId h(2 * e);
    if (arrangement.edge(h).supported) continue;
    const int fa = arrangement.Face(h).value, fb = arrangement.Face(Arrangement::Twin(h)).value;
    if (fa < 0 || fb < 0 || fa >= n || fb >= n || fa == fb) continue;
    if (!stats[fa].kept || !stats[fb].kept) continue;
    candidates.emplace_back(ColourDistance(stats[fa].mean, stats[fb].mean, options), e, fa, fb);
  }
  std::sort(candidates.begin(), candidates.end());

  DisjointSets sets(n);  // the root of a set is its smallest face id
  // Running pixel sums per root, for the region means.
  std::vector<Eigen::Vector3d> sum(n);
  std::vector<int64_t> count(n);
  for (int f = 0; f < n; ++f) sum[f] = stats[f].sum, count[f] = stats[f].count;

  MergeResult result;
  for (const auto& [d_faces, e, fa, fb] : candidates) {
    const int ra = sets.Find(fa), rb = sets.Find(fb);
    if (ra == rb) continue;
    const double d = options.compare_region_means
                         ? ColourDistance(sum[ra] / count[ra], sum[rb] / count[rb], options)
                         : d_faces;
    if (d > options.max_colour_distance) continue;
    const int root = sets.Unite(ra, rb), other = root == ra ? rb : ra;
    sum[root] += sum[other];
    count[root] += count[other];
    ++result.num_merges;
  }
  result.region_of_face.assign(n, -1);
  std::vector<int> region_of_root(n, -1);
  for (int f = 0; f < n; ++f) {
    if (!stats[f].kept) continue;
    const int r = sets.Find(f);
    if (region_of_root[r] < 0) region_of_root[r] = result.num_regions++;
    result.region_of_face[f] = region_of_root[r];
  }
  return result;
}

}  // namespace lineseg
