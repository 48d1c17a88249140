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

Json ManhattanToJson(const ManhattanFrame& f) {
  Json j;
  j["K"] = Json::array();
  for (int r = 0; r < 3; ++r) j["K"].push_back({f.K(r, 0), f.K(r, 1), f.K(r, 2)});
  j["directions"] = Json::array();
  j["image_points"] = Json::array();
  for (int d = 0; d < 3; ++d) {
    const Eigen::Vector3d& v = f.directions[d];
    j["directions"].push_back({RoundTo(v.x(), 9), RoundTo(v.y(), 9), RoundTo(v.z(), 9)});
    if (f.image_points[d]) {
      j["image_points"].push_back(
          {RoundTo(f.image_points[d]->x(), 4), RoundTo(f.image_points[d]->y(), 4)});
    } else {
      j["image_points"].push_back(nullptr);
    }
  }
  if (f.horizon) {
    j["horizon"] = {RoundTo(f.horizon->x(), 9), RoundTo(f.horizon->y(), 9),
                    RoundTo(f.horizon->z(), 6)};
  } else {
    j["horizon"] = nullptr;
  }
  j["segments_per_direction"] = f.segments_per_direction;
  j["focal_source"] = f.focal_source;
  j["score"] = RoundTo(f.score, 3);
  return j;
}

// [a, b, c] of `n` numbers.
Eigen::VectorXd NumberArray(const Json& j, size_t n, const std::string& where) {
  if (!j.is_array() || j.size() != n) {
    throw Error(where + " must be an array of " + std::to_string(n) + " numbers, got " +
                j.dump());
  }
  Eigen::VectorXd v(n);
  for (size_t i = 0; i < n; ++i) {
    if (!j[i].is_number()) throw Error(where + " must hold numbers, got " + j.dump());
    v[i] = j[i].get<double>();
  }
  return v;
}

ManhattanFrame ManhattanFromJson(const Json& j, const std::string& w) {
  ManhattanFrame f;
  const Json& k = Require(j, "K", w);
  if (!k.is_array() || k.size() != 3) throw Error(w + ".K must be a 3x3 array");
  for (int r = 0; r < 3; ++r) {
    f.K.row(r) = NumberArray(k[r], 3, w + ".K[" + std::to_string(r) + "]").transpose();
  }
  const Json& dirs = Require(j, "directions", w);
  const Json& points = Require(j, "image_points", w);
  if (!dirs.is_array() || dirs.size() != 3) throw Error(w + ".directions must hold 3 vectors");
  if (!points.is_array() || points.size() != 3) {
    throw Error(w + ".image_points must hold 3 entries ([x, y] or null)");
  }
  for (int d = 0; d < 3; ++d) {
    const std::string i = "[" + std::to_string(d) + "]";
    f.directions[d] = NumberArray(dirs[d], 3, w + ".directions" + i);
    if (!points[d].is_null()) f.image_points[d] = NumberArray(points[d], 2, w + ".image_points" + i);
  }
  const Json& horizon = Require(j, "horizon", w);
  if (!horizon.is_null()) f.horizon = NumberArray(horizon, 3, w + ".horizon");
  const Json& counts = Require(j, "segments_per_direction", w);
  const Eigen::VectorXd c = NumberArray(counts, 3, w + ".segments_per_direction");
  for (int d = 0; d < 3; ++d) f.segments_per_direction[d] = static_cast<int>(c[d]);
  f.focal_source = String(j, "focal_source", w);
  f.score = Number(j, "score", w);
  return f;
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
  j["line_directions"] = s.line_directions;
  j["manhattan"] = s.manhattan ? ManhattanToJson(*s.manhattan) : Json(nullptr);
  if (!s.manhattan_warning.empty()) j["manhattan_warning"] = s.manhattan_warning;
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
    if (r.label) {
      jr["class"] = RegionClassName(r.label->region_class);
      jr["class_confidence"] = RoundTo(r.label->confidence, 4);
    }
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
  if (schema != kSegmentationSchema && schema != kSegmentationSchemaV1) {
    throw Error(where + ": schema \"" + schema + "\", expected \"" + kSegmentationSchema +
                "\" (or the older \"" + kSegmentationSchemaV1 + "\", read without a Manhattan frame)");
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
  if (j.contains("line_directions")) {
    const Json& dirs = j.at("line_directions");
    if (!dirs.is_array() || (!dirs.empty() && dirs.size() != s.lines.size())) {
      throw Error(where + ".line_directions must be an array with one entry per line (" +
                  std::to_string(s.lines.size()) + ") or empty");
    }
    for (const Json& d : dirs) {
      if (!d.is_number_integer() || d.get<int>() < -1 || d.get<int>() > 2) {
        throw Error(where + ".line_directions must hold 0, 1, 2 or -1, got " + d.dump());
      }
      s.line_directions.push_back(d.get<int>());
    }
  }
  if (j.contains("manhattan") && !j.at("manhattan").is_null()) {
    s.manhattan = ManhattanFromJson(j.at("manhattan"), where + ".manhattan");
  }
  if (j.contains("manhattan_warning")) {
    s.manhattan_warning = String(j, "manhattan_warning", where);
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
    if (jr.contains("class")) {
      RegionLabel label;
      label.region_class = RegionClassFromName(String(jr, "class", w), w + ".class");
      label.confidence = Number(jr, "class_confidence", w);
      if (!(label.confidence >= 0 && label.confidence <= 1)) {
        throw Error(w + ".class_confidence must be in [0, 1], got " +
                    std::to_string(label.confidence));
      }
      r.label = label;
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
  if (j.is_object() && j.contains("schema") && j["schema"] == kSegmentationSchemaV1) {
    return SegmentationFromJson(j, path.string());
  }
  RequireSchema(j, kSegmentationSchema, path);
  return SegmentationFromJson(j, path.string());
}

}  // namespace lineseg
