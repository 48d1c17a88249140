#pragma once
// lineseg.segmentation/1: one segmented image, written by `lineseg segment` and read by
// `lineseg eval`.
//
// { "schema": "lineseg.segmentation/1", "image": "<file name>", "width": W, "height": H,
//   "method": "paper",
//   "params": { ...every option in effect (segmenter/pipeline/options_io.h)... },
//   "lines":   [ [x0, y0, x1, y1], ... ],
//   "regions": [ { "id": 0, "polygons": <MultiPolygon (core/json_io.h)>,
//                  "mean_yuv": [y, u, v], "area": A, "faces": n, "neighbours": [ids] } ],
//   "timing_ms": { "preprocess": t, "edges": t, "lines": t, "intersections": t,
//                  "polygons": t, "homogeneity": t, "merge": t, "total": t } }
//
// Pixel coordinates as in core/geometry.h (origin top-left, pixel centres at integers),
// the same as gt.json. "lines" are the line source's segments (for the paper's method, the
// fitted segments clipped to their chains' extent). Region ids are positions in "regions"
// (sorted by decreasing area); mean_yuv in OpenCV's 8-bit YUV (U, V offset by 128).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "segmenter/pipeline/pipeline.h"

namespace lineseg {

inline constexpr const char* kSegmentationSchema = "lineseg.segmentation/1";

nlohmann::json SegmentationToJson(const Segmentation& segmentation);
// Throws Error naming `where` and the JSON path of the first malformed field.
Segmentation SegmentationFromJson(const nlohmann::json& j, const std::string& where);

// Atomic write (core/file_io.h).
void WriteSegmentation(const std::filesystem::path& path, const Segmentation& segmentation);
// Throws Error naming the file on a missing file, bad JSON, wrong schema or bad field.
Segmentation ReadSegmentation(const std::filesystem::path& path);

}  // namespace lineseg
