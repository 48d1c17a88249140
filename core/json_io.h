#pragma once
// JSON conversions for the core types and checked JSON file reading.
//
//  * Vec2            <-> [x, y]
//  * LineSegment     <-> [x0, y0, x1, y1]
//  * Ring            <-> [[x, y], ...]   (written closed, GeoJSON style: first point repeated
//                                         at the end; a repeated closing point is dropped on read)
//  * Polygon         <-> [outer, hole, ...]
//  * MultiPolygon    <-> [polygon, ...]

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/geometry.h"

namespace lineseg {

using Json = nlohmann::json;
// Sorted keys by construction: nlohmann::json's object is a std::map.

nlohmann::json ToJson(const Vec2& p);
nlohmann::json ToJson(const LineSegment& s);
nlohmann::json ToJson(const Ring& ring);
nlohmann::json ToJson(const Polygon& polygon);
nlohmann::json ToJson(const MultiPolygon& multi_polygon);

// Readers throw Error with `where` (a JSON path such as "objects[3].polygons") on a shape
// mismatch.
Vec2 Vec2FromJson(const nlohmann::json& j, const std::string& where);
LineSegment LineSegmentFromJson(const nlohmann::json& j, const std::string& where);
Ring RingFromJson(const nlohmann::json& j, const std::string& where);
Polygon PolygonFromJson(const nlohmann::json& j, const std::string& where);
MultiPolygon MultiPolygonFromJson(const nlohmann::json& j, const std::string& where);

// Parses a JSON file; throws Error naming the file and the parser's position on failure.
nlohmann::json ReadJsonFile(const std::filesystem::path& path);
// Checks j["schema"] == expected; throws Error naming the file and both schemas otherwise.
void RequireSchema(const nlohmann::json& j, const std::string& expected,
                   const std::filesystem::path& path);
// Writes pretty-printed JSON atomically (see core/file_io.h). Numbers keep full precision.
void WriteJsonFile(const std::filesystem::path& path, const nlohmann::json& j);

// Rounds v to `decimals` decimals, for compact, diffable output of measured values.
double RoundTo(double v, int decimals);

}  // namespace lineseg
