#pragma once
// Stage 10: the objects. Each merged region's exact outline is traced on the half-edge
// structure: its boundary half-edges are those whose face is in the region and whose twin's
// face is not (another region, a face that failed the homogeneity test, or the outside).
// From a boundary half-edge h the next boundary half-edge is found by rotating around
// dest(h) through the region's own faces: g = next(h); while twin(g)'s face is in the
// region, g = next(twin(g)). The cycles have the region on their left, so outer rings come
// out with positive and holes with negative signed area, as core/geometry.h wants.
// Vertices where the outline runs straight on (other lines crossing it) are dropped.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/region.h"
#include "segmenter/arrangement/arrangement.h"
#include "segmenter/homogeneity/homogeneity.h"
#include "segmenter/merge/merge.h"
#include "segmenter/polygons/polygons.h"

namespace lineseg {

struct ObjectsOptions {
  // Regions with fewer pixels are dropped [pixels] (0 keeps every region). Typical 0: the
  // homogeneity test's min_pixels already removes slivers.
  int min_region_pixels = 0;
  // An outline vertex is dropped when it lies within this distance of the chord of its two
  // neighbours [px]. Lines crossing a straight outline leave collinear vertices exactly on
  // it (distance ~1e-12); snapped vertices are off by up to the snap distance, and keeping
  // them costs nothing. Typical 1e-6.
  double collinear_tolerance_px = 1e-6;

  bool Check(std::string* error) const;
};

// Regions (core/region.h) sorted by decreasing area (ties by smallest face id), ids =
// positions. When `faces_of_region` is given, (*faces_of_region)[id] lists the convex faces
// of region id, ascending (Region::faces is their number).
std::vector<Region> BuildObjects(const Arrangement& arrangement,
                                 const std::vector<ConvexPolygon>& polygons,
                                 const std::vector<FaceStats>& stats, const MergeResult& merge,
                                 const ObjectsOptions& options,
                                 std::vector<std::vector<FaceId>>* faces_of_region = nullptr);

// The outline of the set of bounded faces with in_region[f] true, traced as above.
MultiPolygon TraceOutline(const Arrangement& arrangement, const std::vector<char>& in_region,
                          double collinear_tolerance_px);

}  // namespace lineseg
