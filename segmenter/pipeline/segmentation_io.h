#pragma once
// lineseg.segmentation/2: one segmented image, written by `lineseg segment` and read by
// `lineseg eval`.
//
// { "schema": "lineseg.segmentation/2", "image": "<file name>", "width": W, "height": H,
//   "method": "paper",
//   "params": { ...every option in effect (segmenter/pipeline/options_io.h)... },
//   "lines":   [ [x0, y0, x1, y1], ... ],
//   "line_directions": [ d, ... ],   (per line: Manhattan direction 0, 1, 2 or -1 for none;
//                                     [] when the Manhattan stage did not run)
//   "manhattan": null | { "K": [[fx,0,cx],[0,fy,cy],[0,0,1]],
//                         "directions": [[dx,dy,dz] x3],  (unit, camera frame x right,
//                                                          y down, z forward; 0 vertical
//                                                          pointing down, 1 depth, 2 = 0 x 1)
//                         "image_points": [[x,y] or null, x3],
//                         "horizon": [a,b,c] or null,     (a x + b y + c = 0, a^2 + b^2 = 1)
//                         "segments_per_direction": [n0, n1, n2],
//                         "focal_source": "given" | "estimated" | "fallback",
//                         "score": s },
//   "manhattan_warning": "...",      (only when set: why there is no frame / no focal)
//   "regions": [ { "id": 0, "polygons": <MultiPolygon (core/json_io.h)>,
//                  "mean_yuv": [y, u, v], "area": A, "faces": n, "neighbours": [ids],
//                  "class": "floor" | "ceiling" | "wall" | "door" | "other",
//                  "class_confidence": c in [0, 1] } ],   (class: segmenter/semantics;
//                                                          both absent when not classified)
//   "timing_ms": { "preprocess": t, "edges": t, "lines": t, "intersections": t,
//                  "polygons": t, "homogeneity": t, "merge": t, "total": t,
//                  ...other stages, e.g. "manhattan" } }
//
// Pixel coordinates as in core/geometry.h (origin top-left, pixel centres at integers),
// the same as gt.json. "lines" are the line source's segments (for the paper's method, the
// fitted segments clipped to their chains' extent). Region ids are positions in "regions"
// (sorted by decreasing area); mean_yuv in OpenCV's 8-bit YUV (U, V offset by 128).
// The Manhattan frame's definitions: segmenter/manhattan/manhattan.h.
//
// lineseg.segmentation/1 (before the Manhattan frame) is still read: it is /2 without
// "line_directions", "manhattan" and "manhattan_warning" (read as "manhattan": null).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "segmenter/pipeline/pipeline.h"

namespace lineseg {

inline constexpr const char* kSegmentationSchema = "lineseg.segmentation/2";
// The previous schema, still read (see above).
inline constexpr const char* kSegmentationSchemaV1 = "lineseg.segmentation/1";

nlohmann::json SegmentationToJson(const Segmentation& segmentation);
// Throws Error naming `where` and the JSON path of the first malformed field.
Segmentation SegmentationFromJson(const nlohmann::json& j, const std::string& where);

// Atomic write (core/file_io.h).
void WriteSegmentation(const std::filesystem::path& path, const Segmentation& segmentation);
// Throws Error naming the file on a missing file, bad JSON, wrong schema (naming both schemas
// read) or bad field.
Segmentation ReadSegmentation(const std::filesystem::path& path);

}  // namespace lineseg
