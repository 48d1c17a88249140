#pragma once
// JSON conversions for the core types and checked JSON file reading.
//
//  * Vec2            <-> [x, y]
//  * LineSegment     <-> [x0, y0, x1, y1]
//  * Ring            <-> [[x, y], ...]   (written closed, GeoJSON style: first point repeated
//                                         at the end; a repeated closing point is dropped on read)
//  * Polygon         <-> [outer, hole, ...]
//  * MultiPolygon    <-> [polygon, ...]

#include <cstdint>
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

// Limits of every JSON input (files and --set values). Deeper nesting is refused before it
// can exhaust the stack of a recursive walk; larger files are refused before they are read.
constexpr int kMaxJsonDepth = 100;
constexpr std::uintmax_t kMaxJsonFileBytes = 512ull << 20;  // 512 MiB
// |coordinate| above this (px) is refused by the readers of points, segments and rings.
constexpr double kMaxJsonCoordinate = 1e7;

// Parses JSON text from `source` (a file name or e.g. "--set a.b"). Throws Error naming the
// source and, for a number beyond a double (1e309) or nesting deeper than kMaxJsonDepth, the
// field's JSON path (e.g. "lighting.lamps[2].intensity"); syntax errors name the position.
nlohmann::json ParseJson(const std::string& text, const std::string& source);
// As ParseJson, but text that is not JSON at all returns false (so that a --set value may be
// a bare word); the limits still throw Error.
bool TryParseJson(const std::string& text, const std::string& source, nlohmann::json* out);
// Parses a JSON file (at most kMaxJsonFileBytes) with ParseJson's checks.
nlohmann::json ReadJsonFile(const std::filesystem::path& path);
// A short excerpt of `value` for error messages: its compact dump, cut after about
// `max_chars` characters with "..." (never the whole of a large value).
std::string JsonExcerpt(const nlohmann::json& value, size_t max_chars = 60);
// Checks j["schema"] == expected; throws Error naming the file and both schemas otherwise.
void RequireSchema(const nlohmann::json& j, const std::string& expected,
                   const std::filesystem::path& path);
// Writes pretty-printed JSON atomically (see core/file_io.h). Numbers keep full precision.
void WriteJsonFile(const std::filesystem::path& path, const nlohmann::json& j);

// Rounds v to `decimals` decimals, for compact, diffable output of measured values.
double RoundTo(double v, int decimals);

}  // namespace lineseg
