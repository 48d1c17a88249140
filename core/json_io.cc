#include "core/json_io.h"

#include <cmath>

#include "core/error.h"
#include "core/file_io.h"

namespace lineseg {

nlohmann::json ToJson(const Vec2& p) { return {p.x(), p.y()}; }

nlohmann::json ToJson(const LineSegment& s) {
  return {s.p0.x(), s.p0.y(), s.p1.x(), s.p1.y()};
}

nlohmann::json ToJson(const Ring& ring) {
  nlohmann::json j = nlohmann::json::array();
  for (const Vec2& p : ring) j.push_back(ToJson(p));
  if (!ring.empty()) j.push_back(ToJson(ring.front()));
  return j;
}

nlohmann::json ToJson(const Polygon& polygon) {
  nlohmann::json j = nlohmann::json::array();
  j.push_back(ToJson(polygon.outer));
  for (const Ring& h : polygon.holes) j.push_back(ToJson(h));
  return j;
}

nlohmann::json ToJson(const MultiPolygon& multi_polygon) {
  nlohmann::json j = nlohmann::json::array();
  for (const Polygon& p : multi_polygon) j.push_back(ToJson(p));
  return j;
}

namespace {
void RequireArray(const nlohmann::json& j, const std::string& where, size_t min_size) {
  if (!j.is_array() || j.size() < min_size) {
    throw Error(where + ": expected an array of at least " + std::to_string(min_size) +
                " elements, found " + j.dump().substr(0, 80));
  }
}
}  // namespace

Vec2 Vec2FromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) {
    throw Error(where + ": expected [x, y], found " + j.dump().substr(0, 80));
  }
  return Vec2(j[0].get<double>(), j[1].get<double>());
}

LineSegment LineSegmentFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 4) {
    throw Error(where + ": expected [x0, y0, x1, y1], found " + j.dump().substr(0, 80));
  }
  for (const auto& v : j) {
    if (!v.is_number()) throw Error(where + ": coordinates must be numbers");
  }
  return {Vec2(j[0].get<double>(), j[1].get<double>()),
          Vec2(j[2].get<double>(), j[3].get<double>())};
}

Ring RingFromJson(const nlohmann::json& j, const std::string& where) {
  RequireArray(j, where, 3);
  Ring ring;
  for (size_t i = 0; i < j.size(); ++i) {
    ring.push_back(Vec2FromJson(j[i], where + "[" + std::to_string(i) + "]"));
  }
  if (ring.size() > 3 && ring.front() == ring.back()) ring.pop_back();
  return ring;
}

Polygon PolygonFromJson(const nlohmann::json& j, const std::string& where) {
  RequireArray(j, where, 1);
  Polygon p;
  p.outer = RingFromJson(j[0], where + "[0]");
  for (size_t i = 1; i < j.size(); ++i) {
    p.holes.push_back(RingFromJson(j[i], where + "[" + std::to_string(i) + "]"));
  }
  return p;
}

MultiPolygon MultiPolygonFromJson(const nlohmann::json& j, const std::string& where) {
  RequireArray(j, where, 0);
  MultiPolygon mp;
  for (size_t i = 0; i < j.size(); ++i) {
    mp.push_back(PolygonFromJson(j[i], where + "[" + std::to_string(i) + "]"));
  }
  return mp;
}

nlohmann::json ReadJsonFile(const std::filesystem::path& path) {
  const std::string text = ReadFile(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error("malformed JSON in " + path.string() + ": " + e.what());
  }
}

void RequireSchema(const nlohmann::json& j, const std::string& expected,
                   const std::filesystem::path& path) {
  if (!j.is_object() || !j.contains("schema") || !j["schema"].is_string()) {
    throw Error(path.string() + ": no \"schema\" field; expected \"" + expected + "\"");
  }
  const std::string found = j["schema"].get<std::string>();
  if (found != expected) {
    throw Error(path.string() + ": schema \"" + found + "\", expected \"" + expected + "\"");
  }
}

void WriteJsonFile(const std::filesystem::path& path, const nlohmann::json& j) {
  WriteFileAtomic(path, j.dump(1) + "\n");
}

double RoundTo(double v, int decimals) {
  const double s = std::pow(10.0, decimals);
  return std::round(v * s) / s;
}

}  // namespace lineseg
