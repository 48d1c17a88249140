#include "segmenter/objects/objects.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/error.h"
#include "core/option_checks.h"

namespace lineseg {

bool ObjectsOptions::Check(std::string* error) const {
  LINESEG_OPTION_GE("objects", min_region_pixels, 0);
  LINESEG_OPTION_IN("objects", collinear_tolerance_px, 0, 1);
  return true;
}

namespace {

// Drops the vertices within `tol` of the chord of their two neighbours and between them
// (straight-on vertices). With a tolerance far below a pixel, testing each vertex against
// its original neighbours is enough: a straight run a-b-c-d loses b and c alike.
Ring DropCollinear(const Ring& ring, double tol) {
  const size_t m = ring.size();
  if (m <= 3) return ring;
  Ring out;
  for (size_t k = 0; k < m; ++k) {
    const Vec2& p = ring[(k + m - 1) % m];
    const Vec2& q = ring[k];
    const Vec2& r = ring[(k + 1) % m];
    const Vec2 pr = r - p;
    const double len = pr.norm();
    const bool straight = len > 0 &&
                          std::abs(pr.x() * (q - p).y() - pr.y() * (q - p).x()) / len <= tol &&
                          (q - p).dot(pr) > 0 && (r - q).dot(pr) > 0;
    if (!straight) out.push_back(q);
  }
  return out.size() >= 3 ? out : ring;
}

// Winding-number point-in-ring test.
bool InsideRing(const Vec2& p, const Ring& ring) {
  int winding = 0;
  const size_t n = ring.size();
  for (size_t k = 0; k < n; ++k) {
    const Vec2& a = ring[k];
    const Vec2& b = ring[(k + 1) % n];
    const double side = (b - a).x() * (p - a).y() - (b - a).y() * (p - a).x();
    if (a.y() <= p.y()) {
      if (b.y() > p.y() && side > 0) ++winding;
    } else if (b.y() <= p.y() && side < 0) {
      --winding;
    }
  }
  return winding != 0;
}

// Outlines of all regions: region_of_face[f] for bounded faces (-1: in no region).
std::vector<MultiPolygon> TraceRegions(const Arrangement& a, const std::vector<int>& region_of_face,
                                       int num_regions, double tol,
                                       std::vector<std::vector<int>>* neighbours) {
  auto region = [&](HalfEdgeId h) {
    const int f = a.Face(h).value;
    return f >= 0 && f < static_cast<int>(region_of_face.size()) ? region_of_face[f] : -1;
  };
  std::vector<std::vector<Ring>> rings(num_regions);
  if (neighbours) neighbours->assign(num_regions, {});
  std::vector<char> visited(a.NumHalfEdges(), 0);
  for (int hi = 0; hi < a.NumHalfEdges(); ++hi) {
    const HalfEdgeId start(hi);
    const int r = region(start);
    if (r < 0 || visited[hi]) continue;
    const int s = region(Arrangement::Twin(start));
    if (s == r) continue;
    Ring ring;
    HalfEdgeId h = start;
    do {
      visited[h.value] = 1;
      ring.push_back(a.OriginPosition(h));
      const int other = region(Arrangement::Twin(h));
      if (neighbours && other >= 0) (*neighbours)[r].push_back(other);
      HalfEdgeId g = a.Next(h);
      while (region(Arrangement::Twin(g)) == r) g = a.Next(Arrangement::Twin(g));
      h = g;
    } while (h != start && static_cast<int>(ring.size()) <= a.NumHalfEdges());
    rings[r].push_back(DropCollinear(ring, tol));
  }
  std::vector<MultiPolygon> outlines(num_regions);
  for (int r = 0; r < num_regions; ++r) {
    std::vector<Ring> holes;
    MultiPolygon& mp = outlines[r];
    for (Ring& ring : rings[r]) {
      if (SignedArea(ring) > 0) {
        mp.push_back({std::move(ring), {}});
      } else {
        holes.push_back(std::move(ring));
      }
    }
    for (Ring& hole : holes) {
      if (mp.empty()) break;
      size_t best = 0;
      if (mp.size() > 1) {
        // A point just inside the hole (to the right of its first edge) lies inside the
        // outer ring that encloses it; the smallest such ring is the hole's.
        const Vec2 d = hole[1 % hole.size()] - hole[0];
        const Vec2 probe = 0.5 * (hole[0] + hole[1 % hole.size()]) +
                           1e-6 * Vec2(d.y(), -d.x()) / std::max(d.norm(), 1e-300);
        double best_area = std::numeric_limits<double>::infinity();
        for (size_t k = 0; k < mp.size(); ++k) {
          const double area = SignedArea(mp[k].outer);
          if (area < best_area && InsideRing(probe, mp[k].outer)) best = k, best_area = area;
        }
      }
      mp[best].holes.push_back(std::move(hole));
    }
    if (neighbours) {
      auto& nb = (*neighbours)[r];
      std::sort(nb.begin(), nb.end());
      nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    }
  }
  return outlines;
}

}  // namespace

MultiPolygon TraceOutline(const Arrangement& arrangement, const std::vector<char>& in_region,
                          double collinear_tolerance_px) {
  std::vector<int> region_of_face(in_region.size());
  for (size_t f = 0; f < in_region.size(); ++f) region_of_face[f] = in_region[f] ? 0 : -1;
  return TraceRegions(arrangement, region_of_face, 1, collinear_tolerance_px, nullptr)[0];
}

std::vector<Region> BuildObjects(const Arrangement& arrangement,
                                 const std::vector<ConvexPolygon>& polygons,
                                 const std::vector<FaceStats>& stats, const MergeResult& merge,
                                 const ObjectsOptions& options,
                                 std::vector<std::vector<FaceId>>* faces_of_region) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  const int num_regions = merge.num_regions;
  std::vector<Region> regions(num_regions);
  std::vector<std::vector<FaceId>> faces(num_regions);
  std::vector<Eigen::Vector3d> sums(num_regions, Eigen::Vector3d::Zero());
  for (int f = 0; f < static_cast<int>(merge.region_of_face.size()); ++f) {
    const int r = merge.region_of_face[f];
    if (r < 0) continue;
    faces[r].push_back(FaceId(f));
    ++regions[r].faces;
    regions[r].pixel_count += stats[f].count;
    regions[r].area += polygons[f].area;
    sums[r] += stats[f].sum;
  }
  std::vector<std::vector<int>> neighbours;
  std::vector<MultiPolygon> outlines =
      TraceRegions(arrangement, merge.region_of_face, num_regions,
                   options.collinear_tolerance_px, &neighbours);
  for (int r = 0; r < num_regions; ++r) {
    regions[r].polygons = std::move(outlines[r]);
    if (regions[r].pixel_count > 0) {
      regions[r].mean_yuv = sums[r] / static_cast<double>(regions[r].pixel_count);
    }
    regions[r].neighbours = neighbours[r];
  }
  // Keep, sort by decreasing area, renumber, remap neighbours.
  std::vector<int> order;
  for (int r = 0; r < num_regions; ++r) {
    if (regions[r].pixel_count >= options.min_region_pixels) order.push_back(r);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return regions[a].area > regions[b].area; });
  std::vector<int> new_id(num_regions, -1);
  for (size_t k = 0; k < order.size(); ++k) new_id[order[k]] = static_cast<int>(k);
  std::vector<Region> out;
  out.reserve(order.size());
  if (faces_of_region) faces_of_region->clear();
  for (size_t k = 0; k < order.size(); ++k) {
    if (faces_of_region) faces_of_region->push_back(std::move(faces[order[k]]));
    Region region = std::move(regions[order[k]]);
    region.id = static_cast<int>(k);
    std::vector<int> nb;
    for (int n : region.neighbours) {
      if (new_id[n] >= 0) nb.push_back(new_id[n]);
    }
    std::sort(nb.begin(), nb.end());
    region.neighbours = std::move(nb);
    out.push_back(std::move(region));
  }
  return out;
}

}  // namespace lineseg
