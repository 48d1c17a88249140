#pragma once
// The ground truth of one rendered view and its file format, schema "lineseg.gt/1":
//
//   { "schema": "lineseg.gt/1", "width": 384, "height": 288,
//     "camera": { "K": [[fx,0,cx],[0,fy,cy],[0,0,1]], "cam_from_world": [[4x4, row-major]] },
//     "lighting": { ...the effective lighting values (scene/ EffectiveLighting)... },
//     "objects": [ { "id": 3, "class": "door", "polygons": MultiPolygon, "area": 1234.5 } ],
//     "lines":   [ { "segment": [x0,y0,x1,y1], "kind": "wall-floor" } ] }
//
// Pixel coordinates and MultiPolygon shape as in core/geometry.h and core/json_io.h. `id`
// is the value of the object's pixels in ids.png; objects with no visible area are omitted.
// `kind` is one of kLineKinds.

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "scenegen/world/world.h"

namespace lineseg::scenegen {

inline constexpr const char* kGroundTruthSchema = "lineseg.gt/1";
inline const std::vector<std::string> kLineKinds = {"wall-floor", "wall-ceiling", "wall-wall",
                                                    "door-frame", "opening"};

struct GtObject {
  int id = 0;
  ObjectClass object_class = ObjectClass::kOther;
  MultiPolygon polygons;  // visible part, pixel coordinates
  double area = 0;        // px^2
};

struct GtLine {
  LineSegment segment;
  std::string kind;
};

struct GroundTruth {
  int width = 0, height = 0;
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  Eigen::Matrix4d cam_from_world = Eigen::Matrix4d::Identity();
  nlohmann::json lighting = nlohmann::json::object();
  std::vector<GtObject> objects;  // sorted by id
  std::vector<GtLine> lines;
};

nlohmann::json GroundTruthToJson(const GroundTruth& gt);
// Throws Error naming `where` and the JSON path on a schema or shape mismatch.
GroundTruth GroundTruthFromJson(const nlohmann::json& j, const std::string& where);

// Reads DIR/<scene>/gt.json (or any file in the schema). Throws Error on a missing file,
// malformed JSON, a wrong schema or a malformed field.
GroundTruth ReadGroundTruth(const std::filesystem::path& path);
// Writes atomically.
void WriteGroundTruth(const std::filesystem::path& path, const GroundTruth& gt);

}  // namespace lineseg::scenegen
