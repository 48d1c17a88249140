#include "segmenter/pipeline/segmentation_io.h"

#include <algorithm>
#include <iterator>

#include "core/error.h"
#include "core/json_io.h"

namespace lineseg {
namespace {

using Json = nlohmann::json;

const Json& Require(const Json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw Error(where + ": missing \"" + key + "\"");
  return j.at(key);
}

double Number(const Json& j, const char* key, const std::string& where) {
  const Json& v = Require(j, key, where);
  if (!v.is_number()) throw Error(where + "." + key + " must be a number, got " + JsonExcerpt(v));
  return v.get<double>();
}

int Integer(const Json& j, const char* key, const std::string& where) {
  const Json& v = Require(j, key, where);
  if (!v.is_number_integer()) {
    throw Error(where + "." + key + " must be an integer, got " + JsonExcerpt(v));
  }
  return v.get<int>();
}

std::string String(const Json& j, const char* key, const std::string& where) {
  const Json& v = Require(j, key, where);
  if (!v.is_string()) throw Error(where + "." + key + " must be a string, got " + JsonExcerpt(v));
  return v.get<std::string>();
}

}  // namespace

Json SegmentationToJson(const Segmentation& s) {
  Json j;
  j["schema"] = kSegmentationSchema;
  j["image"] = s.image;
  j["width"] = s.width;
  j["height"] = s.height;
  j["method"] = s.method;
  j["params"] = s.params.is_null() ? Json::object() : s.params;
  j["lines"] = Json::array();
  for (const LineSegment& l : s.lines) j["lines"].push_back(ToJson(l));
  j["regions"] = Json::array();
  for (const Region& r : s.regions) {
    Json jr;
    jr["id"] = r.id;
    jr["polygons"] = ToJson(r.polygons);
    jr["mean_yuv"] = {RoundTo(r.mean_yuv[0], 3), RoundTo(r.mean_yuv[1], 3),
                      RoundTo(r.mean_yuv[2], 3)};
    jr["area"] = r.area;
    jr["faces"] = r.faces;
    jr["neighbours"] = r.neighbours;
    j["regions"].push_back(std::move(jr));
  }
  const Timing& t = s.timing_ms;
  j["timing_ms"] = {{"preprocess", RoundTo(t.preprocess, 4)},
                    {"edges", RoundTo(t.edges, 4)},
                    {"lines", RoundTo(t.lines, 4)},
                    {"intersections", RoundTo(t.intersections, 4)},
                    {"polygons", RoundTo(t.polygons, 4)},
                    {"homogeneity", RoundTo(t.homogeneity, 4)},
                    {"merge", RoundTo(t.merge, 4)},
                    {"total", RoundTo(t.total, 4)}};
  for (const auto& [name, ms] : t.extra) j["timing_ms"][name] = RoundTo(ms, 4);
  if (!s.validation_error.empty()) j["validation_error"] = s.validation_error;
  if (!s.partition_warning.empty()) j["partition_warning"] = s.partition_warning;
  return j;
}

Segmentation SegmentationFromJson(const Json& j, const std::string& where) {
  Segmentation s;
  const std::string schema = String(j, "schema", where);
  if (schema != kSegmentationSchema) {
    throw Error(where + ": schema \"" + schema + "\", expected \"" + kSegmentationSchema + "\"");
  }
  s.image = String(j, "image", where);
  s.width = Integer(j, "width", where);
  s.height = Integer(j, "height", where);
  if (s.width <= 0 || s.height <= 0) throw Error(where + ": width and height must be positive");
  s.method = String(j, "method", where);
  s.params = Require(j, "params", where);
  if (!s.params.is_object()) throw Error(where + ".params must be an object");
  const Json& lines = Require(j, "lines", where);
  if (!lines.is_array()) throw Error(where + ".lines must be an array");
  for (size_t i = 0; i < lines.size(); ++i) {
    s.lines.push_back(LineSegmentFromJson(lines[i], where + ".lines[" + std::to_string(i) + "]"));
  }
  const Json& regions = Require(j, "regions", where);
  if (!regions.is_array()) throw Error(where + ".regions must be an array");
  for (size_t i = 0; i < regions.size(); ++i) {
    const std::string w = where + ".regions[" + std::to_string(i) + "]";
    const Json& jr = regions[i];
    Region r;
    r.id = Integer(jr, "id", w);
    r.polygons = MultiPolygonFromJson(Require(jr, "polygons", w), w + ".polygons");
    const Json& mean = Require(jr, "mean_yuv", w);
    if (!mean.is_array() || mean.size() != 3 || !mean[0].is_number() || !mean[1].is_number() ||
        !mean[2].is_number()) {
      throw Error(w + ".mean_yuv must be [y, u, v], got " + JsonExcerpt(mean));
    }
    r.mean_yuv = Eigen::Vector3d(mean[0].get<double>(), mean[1].get<double>(),
                                 mean[2].get<double>());
    r.area = Number(jr, "area", w);
    r.faces = Integer(jr, "faces", w);
    const Json& nb = Require(jr, "neighbours", w);
    if (!nb.is_array()) throw Error(w + ".neighbours must be an array of region ids");
    for (const Json& n : nb) {
      if (!n.is_number_integer()) throw Error(w + ".neighbours must hold integers");
      r.neighbours.push_back(n.get<int>());
    }
    s.regions.push_back(std::move(r));
  }
  const Json& t = Require(j, "timing_ms", where);
  const std::string wt = where + ".timing_ms";
  s.timing_ms = {Number(t, "preprocess", wt),    Number(t, "edges", wt),
                 Number(t, "lines", wt),         Number(t, "intersections", wt),
                 Number(t, "polygons", wt),      Number(t, "homogeneity", wt),
                 Number(t, "merge", wt),         Number(t, "total", wt)};
  // Other methods' stages (Timing::extra), in key order.
  for (const auto& [name, value] : t.items()) {
    static const char* kStandard[] = {"preprocess", "edges", "lines", "intersections",
                                      "polygons", "homogeneity", "merge", "total"};
    if (std::find(std::begin(kStandard), std::end(kStandard), name) != std::end(kStandard))
      continue;
    s.timing_ms.extra.emplace_back(name, Number(t, name.c_str(), wt));
  }
  if (j.contains("validation_error")) s.validation_error = String(j, "validation_error", where);
  if (j.contains("partition_warning")) {
    s.partition_warning = String(j, "partition_warning", where);
  }
  return s;
}

void WriteSegmentation(const std::filesystem::path& path, const Segmentation& segmentation) {
  WriteJsonFile(path, SegmentationToJson(segmentation));
}

Segmentation ReadSegmentation(const std::filesystem::path& path) {
  const Json j = ReadJsonFile(path);
  RequireSchema(j, kSegmentationSchema, path);
  return SegmentationFromJson(j, path.string());
}

}  // namespace lineseg
