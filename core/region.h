#pragma once
// One region of a segmentation, whatever made it: the paper's stage 10 and ISSA (a union of
// convex faces of the line arrangement), and the pixel baselines (a union of pixels). It is
// what lineseg.segmentation/1 holds per region (segmenter/pipeline/segmentation_io.h) and
// what eval scores (eval/metrics/region_metrics.h).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry.h"

namespace lineseg {

// What a region is (segmenter/semantics/semantics.h classifies them).
enum class RegionClass { kFloor, kCeiling, kWall, kDoor, kOther };

struct RegionLabel {
  RegionClass region_class = RegionClass::kOther;
  double confidence = 0;  // [0, 1]
};

struct Region {
  int id = 0;              // index in its list
  MultiPolygon polygons;   // exact outline, holes included (conventions: core/geometry.h)
  Eigen::Vector3d mean_yuv = Eigen::Vector3d::Zero();  // pixel-weighted mean (Y, U, V)
  // Geometric area of the outline [px^2]. A pixel method's outline runs along pixel
  // borders, so there it equals the pixel count exactly.
  double area = 0.0;
  // Pixels of the processed image whose centre lies inside (the homogeneity statistics'
  // count). Not in segmentation files: 0 for a region read from one.
  int64_t pixel_count = 0;
  int faces = 0;                // convex faces of the arrangement it unites; 0 for pixel methods
  std::vector<int> neighbours;  // ids of regions sharing an edge with it, ascending
  // Its class and confidence (segmenter/semantics/semantics.h); nullopt when not classified.
  std::optional<RegionLabel> label;
};

}  // namespace lineseg
