#pragma once
// Scene descriptions: the JSON a user writes (scenes/*.json, documented field by field in
// scenes/README.md), its validation, the procedural random corridors, and the translation
// into a renderable World, a Camera and CameraEffects (scenegen/world/world.h).
//
// Every field lives in one registry (SceneFields()): path, type, unit, default and valid
// range. Parsing walks the registry, so defaults, range checks, the unknown-field
// suggestions, `--list-fields` and the README table all come from the same place.
//
// Geometry of a wall (used by doors, windows, openings and distractors): each wall has a
// coordinate s along it and z up. Left wall (y = +width/2) and right wall (y = -width/2):
// s = x, from the start of the corridor. End wall (x = length): s = y, the lateral offset
// from the corridor axis, positive to the left. `position_m` is always the s of an item's
// centre.

#include <cstdint>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/option_table.h"
#include "scenegen/world/world.h"

namespace lineseg::scenegen {

enum class WallSide { kLeft, kRight, kEnd };

struct MaterialSpec {
  glm::vec3 color{0.0f};        // linear RGB albedo
  std::string texture;          // "flat", "tiles" or "wood"
  double noise = 0;             // relative albedo variation
  double tile_size_m = 0;
  double grout_width_m = 0;
  glm::vec3 grout_color{0.0f};
  double gloss = 0;
  double shininess = 0;
};

struct DoorSpec {
  WallSide wall = WallSide::kLeft;
  double position_m = 0, width_m = 0, height_m = 0, recess_m = 0, frame_width_m = 0;
  glm::vec3 color{0.0f};
  double open_angle_deg = 0;  // 0 = closed; the leaf swings into the room behind the wall
  bool hinge_far = false;     // hinge at the larger-s side of the opening
};

// A side branch: a full-height gap in a side wall with a corridor of `depth_m` behind it.
struct OpeningSpec {
  WallSide wall = WallSide::kLeft;
  double position_m = 0, width_m = 0, depth_m = 0;
};

// A window: a hole in a wall with nothing but sky (the background) behind it.
struct WindowSpec {
  WallSide wall = WallSide::kLeft;
  double position_m = 0, width_m = 0, sill_m = 0, height_m = 0, depth_m = 0;
};

// A box on a wall that is not structure (notice board, poster, extinguisher box, vent).
struct DistractorSpec {
  std::string type;
  WallSide wall = WallSide::kLeft;
  double position_m = 0, bottom_m = 0, width_m = 0, height_m = 0, depth_m = 0;
  glm::vec3 color{0.0f};
};

struct Scene {
  std::string name;         // from the file name or "random-s<seed>-<index>"
  std::string description;
  struct Geometry {
    double width_m = 0, height_m = 0, length_m = 0;
    bool end_wall = true;
    std::vector<DoorSpec> doors;
    std::vector<OpeningSpec> openings;
    std::vector<WindowSpec> windows;
    std::vector<DistractorSpec> distractors;
    bool baseboard = true;
    double baseboard_height_m = 0, baseboard_depth_m = 0;
    bool lamps = true;
    double lamp_spacing_m = 0, lamp_first_m = 0, lamp_length_m = 0, lamp_width_m = 0,
           lamp_thickness_m = 0;
  } geometry;
  struct Materials {
    MaterialSpec floor, walls, ceiling, doors, frames, baseboards, rooms;
  } materials;
  struct CameraPose {
    double x_m = 0, y_m = 0, height_m = 0, pitch_deg = 0, yaw_deg = 0, roll_deg = 0;
    double hfov_deg = 0, near_m = 0;
    int width = 0, height = 0;
  } camera;
  struct Lighting {
    double ambient = 0, color_temperature_k = 0, lamp_intensity = 0, lamp_falloff_m = 0;
    double exposure = 0;
    glm::vec3 background{0.0f};
    bool sun = false;
    double sun_azimuth_deg = 0, sun_elevation_deg = 0, sun_intensity = 0,
           sun_color_temperature_k = 0;
  } lighting;
  struct Effects {
    double shot_noise = 0, read_noise = 0, gamma = 0, vignetting = 0, blur_sigma_px = 0;
    int jpeg_quality = 0;
    uint64_t noise_seed = 0;
  } effects;
};

// ---- The field registry -------------------------------------------------------------------

// Scene fields are options like any other (core/option_table.h): path, type, default,
// range, unit, meaning; paths like "geometry.width_m", list items "geometry.doors[].width_m".
using FieldType = OptionType;
using FieldSpec = OptionSpec;

const std::vector<FieldSpec>& SceneFields();
// The registry as a Markdown table (the one in scenes/README.md between the field markers).
std::string FieldTableMarkdown();

// ---- Parsing ------------------------------------------------------------------------------

// Checks `raw` against the registry and returns it with every default filled in. Throws
// Error prefixed with `where` (a file name) naming the field path: unknown fields (with the
// nearest known key), wrong types, values out of range (with the range).
nlohmann::json NormalizeSceneJson(const nlohmann::json& raw, const std::string& where);

// Normalizes, converts and checks the geometry (CheckSceneGeometry). Throws Error.
Scene SceneFromJson(const nlohmann::json& raw, const std::string& name, const std::string& where);

// Impossible geometry: a door (with its frame) wider than its wall or taller than the
// corridor, overlapping doors/openings/windows/distractors, items on a missing end wall,
// a camera outside the corridor. Throws Error naming the field paths.
// The most ceiling lamps a scene may have: the renderer's point-light limit (MAX_LIGHTS of
// scenegen/render/shaders.h). geometry.lamps.spacing_m, first_m and length_m decide the count.
constexpr int kMaxLamps = 64;

void CheckSceneGeometry(const Scene& scene, const std::string& where);

// Applies "path=value" (e.g. "lighting.exposure=0.3", "geometry.doors[0].open_angle_deg=40")
// to a NORMALIZED scene JSON. The path must exist (unknown keys get the nearest known one
// as a suggestion); the value is parsed as JSON, else taken as a string. Re-normalize after.
void ApplyOverride(nlohmann::json* normalized, const std::string& assignment);

// ---- Random corridors ---------------------------------------------------------------------

// A procedural corridor (ranges in scenes/README.md, "Random corridors"). Deterministic:
// the same (seed, index) gives the same JSON on every platform (own sampling from
// std::mt19937_64, no std distributions).
nlohmann::json RandomSceneJson(uint64_t seed, int index);
Scene RandomScene(uint64_t seed, int index);
std::string RandomSceneName(uint64_t seed, int index);

// ---- Into the renderable world ------------------------------------------------------------

// Linear RGB of a black body at `kelvin` as seen by a camera white-balanced for 5500 K,
// normalized to luminance 1. See scene.cc for the approximation.
glm::vec3 ColorTemperatureToRgb(double kelvin);

World BuildWorld(const Scene& scene);
Camera MakeCamera(const Scene& scene);
CameraEffects MakeEffects(const Scene& scene);
// The effective lighting values (gt.json "lighting"): the scene's lighting fields plus the
// derived lamp/sun colours and the sun direction.
nlohmann::json EffectiveLighting(const Scene& scene);

}  // namespace lineseg::scenegen
