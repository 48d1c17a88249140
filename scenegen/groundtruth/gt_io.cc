#include "scenegen/groundtruth/gt_io.h"

#include <algorithm>

#include "core/error.h"
#include "core/json_io.h"

namespace lineseg::scenegen {
namespace {

using Json = nlohmann::json;

const Json& Field(const Json& j, const std::string& key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw Error(where + ": missing field '" + key + "'");
  return j[key];
}

template <int R, int C>
Eigen::Matrix<double, R, C> MatrixFromJson(const Json& j, const std::string& where) {
  Eigen::Matrix<double, R, C> m;
  if (!j.is_array() || j.size() != R) {
    throw Error(where + ": expected a " + std::to_string(R) + "x" + std::to_string(C) + " matrix");
  }
  for (int r = 0; r < R; ++r) {
    if (!j[r].is_array() || j[r].size() != C) {
      throw Error(where + ": expected a " + std::to_string(R) + "x" + std::to_string(C) + " matrix");
    }
    for (int c = 0; c < C; ++c) {
      if (!j[r][c].is_number()) throw Error(where + ": matrix entries must be numbers");
      m(r, c) = j[r][c].get<double>();
    }
  }
  return m;
}

template <typename M>
Json MatrixToJson(const M& m) {
  Json out = Json::array();
  for (int r = 0; r < m.rows(); ++r) {
    Json row = Json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(row);
  }
  return out;
}

}  // namespace

nlohmann::json GroundTruthToJson(const GroundTruth& gt) {
  Json j;
  j["schema"] = kGroundTruthSchema;
  j["width"] = gt.width;
  j["height"] = gt.height;
  j["camera"] = {{"K", MatrixToJson(gt.K)}, {"cam_from_world", MatrixToJson(gt.cam_from_world)}};
  j["lighting"] = gt.lighting;
  j["objects"] = Json::array();
  for (const GtObject& o : gt.objects) {
    j["objects"].push_back({{"id", o.id},
                            {"class", ObjectClassName(o.object_class)},
                            {"polygons", ToJson(o.polygons)},
                            {"area", RoundTo(o.area, 3)}});
  }
  j["lines"] = Json::array();
  for (const GtLine& l : gt.lines) {
    j["lines"].push_back({{"segment", ToJson(l.segment)}, {"kind", l.kind}});
  }
  return j;
}

GroundTruth GroundTruthFromJson(const nlohmann::json& j, const std::string& where) {
  GroundTruth gt;
  const Json& w = Field(j, "width", where);
  const Json& h = Field(j, "height", where);
  if (!w.is_number_integer() || !h.is_number_integer() || w.get<int>() <= 0 || h.get<int>() <= 0) {
    throw Error(where + ": width and height must be positive integers");
  }
  gt.width = w.get<int>();
  gt.height = h.get<int>();
  const Json& cam = Field(j, "camera", where);
  gt.K = MatrixFromJson<3, 3>(Field(cam, "K", where + ": camera"), where + ": camera.K");
  gt.cam_from_world = MatrixFromJson<4, 4>(Field(cam, "cam_from_world", where + ": camera"),
                                           where + ": camera.cam_from_world");
  gt.lighting = Field(j, "lighting", where);
  const Json& objects = Field(j, "objects", where);
  if (!objects.is_array()) throw Error(where + ": objects must be a list");
  for (size_t i = 0; i < objects.size(); ++i) {
    const std::string at = where + ": objects[" + std::to_string(i) + "]";
    const Json& o = objects[i];
    GtObject obj;
    const Json& id = Field(o, "id", at);
    if (!id.is_number_integer() || id.get<int>() <= 0 || id.get<int>() > 65535) {
      throw Error(at + ".id must be an integer in [1, 65535]");
    }
    obj.id = id.get<int>();
    const Json& cls = Field(o, "class", at);
    if (!cls.is_string()) throw Error(at + ".class must be a string");
    obj.object_class = ObjectClassFromName(cls.get<std::string>(), at + ".class");
    obj.polygons = MultiPolygonFromJson(Field(o, "polygons", at), at + ".polygons");
    const Json& area = Field(o, "area", at);
    if (!area.is_number()) throw Error(at + ".area must be a number");
    obj.area = area.get<double>();
    gt.objects.push_back(std::move(obj));
  }
  const Json& lines = Field(j, "lines", where);
  if (!lines.is_array()) throw Error(where + ": lines must be a list");
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string at = where + ": lines[" + std::to_string(i) + "]";
    GtLine line;
    line.segment = LineSegmentFromJson(Field(lines[i], "segment", at), at + ".segment");
    const Json& kind = Field(lines[i], "kind", at);
    if (!kind.is_string() ||
        std::find(kLineKinds.begin(), kLineKinds.end(), kind.get<std::string>()) == kLineKinds.end()) {
      throw Error(at + ".kind = " + JsonExcerpt(kind) +
                  " is not one of wall-floor, wall-ceiling, wall-wall, door-frame, opening");
    }
    line.kind = kind.get<std::string>();
    gt.lines.push_back(std::move(line));
  }
  return gt;
}

GroundTruth ReadGroundTruth(const std::filesystem::path& path) {
  const Json j = ReadJsonFile(path);
  RequireSchema(j, kGroundTruthSchema, path);
  return GroundTruthFromJson(j, path.string());
}

void WriteGroundTruth(const std::filesystem::path& path, const GroundTruth& gt) {
  WriteJsonFile(path, GroundTruthToJson(gt));
}

}  // namespace lineseg::scenegen
