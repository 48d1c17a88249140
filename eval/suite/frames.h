#pragma once
// The frames of an evaluation suite: which views, with which scene overrides and sweep
// values, and their rendered files.
//
// A suite is a folder of scene JSON files (scenes/*.json, sorted by name) plus optionally
// `random_count` procedural corridors (scenegen RandomSceneJson(seed, index), named
// `random_<seed>_<index>` as in eval/RESULTS_SCHEMA.md). Every frame's scene is the
// NORMALIZED scene JSON (every default filled in) after the suite's --set overrides and
// the frame's sweep overrides.
//
// Rendered files of a frame, in FRAMES_DIR/<FrameDirName(frame)>/:
//   image.png  what the camera delivers (CV_8UC3)
//   ids.png    16-bit instance ids (0 = nothing), for overlays
//   gt.json    lineseg.gt/1 with the effective lighting (scenegen/groundtruth/gt_io.h)
//   scene.json the normalized scene JSON the files were rendered from
//   render_version.txt  the renderer that drew them (scenegen/render/render_version.h)
// Reuse rule: a frame folder is reused (not rendered again) exactly when its scene.json
// parses and equals the frame's normalized scene JSON and its render_version.txt is this
// build's kRenderVersion; its image.png and gt.json must then
// be readable, else Error naming the file (delete the folder to re-render). A folder whose
// scene.json differs or is absent is rendered again and overwritten (each file atomically).
// So an edited scene file, a new --set, a new sweep value or a new renderer never reuses
// stale pixels.

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "scenegen/groundtruth/gt_io.h"

namespace lineseg::scenegen {
class Renderer;
}

namespace lineseg::eval {

// The illumination sweep axes (issue 6), one lighting axis at a time; kNone for a plain
// frame. Their names (RESULTS_SCHEMA.md) are SweepAxisName's.
enum class SweepAxis {
  kNone,
  kExposure,
  kColorTemperature,
  kLamps,
  kLampIntensity,
  kSun,
  kSunIntensity,
  kFloorGloss,
  kNoise,
};
// "none", "exposure", "color_temperature", "lamps", "lamp_intensity", "sun",
// "sun_intensity", "floor_gloss", "noise".
const char* SweepAxisName(SweepAxis axis);
// The axis of a name (not "none"); throws Error listing the valid names.
SweepAxis ParseSweepAxis(const std::string& name);
// Every axis but kNone, in the order above.
const std::vector<SweepAxis>& SweepAxes();

// A random corridor's recipe: RandomSceneJson(seed, index), normalized, the overrides
// applied in order (shared by every frame of a suite).
struct RandomSceneRecipe {
  uint64_t seed = 1;
  int index = 0;
  std::shared_ptr<const std::vector<std::string>> overrides;
};

struct FrameSpec {
  std::string scene;                     // scene name (file stem or random_<seed>_<index>)
  SweepAxis sweep = SweepAxis::kNone;    // the frame's sweep axis
  double sweep_value = 0.0;              // the axis value (0 for kNone)
  // Normalized, overrides applied; null for a plain random frame, whose scene is made again
  // from `random` when asked for (a scene's JSON takes some 26 kB of memory: 10 000 frames
  // held 260 MB, issue 15). Set it to override the recipe.
  nlohmann::json scene_json;
  std::optional<RandomSceneRecipe> random;
  // scene_json when set, else the recipe's scene (Error when there is neither).
  nlohmann::json SceneJson() const;
};

struct SuiteSpec {
  std::filesystem::path scenes_dir;   // folder of *.json scenes; empty: none
  int random_count = 0;               // procedural scenes RandomSceneJson(seed, 0..count-1)
  uint64_t random_seed = 1;
  std::vector<std::string> overrides;  // "key=value" (lineseg render --set keys), in order
  bool Check(std::string* error) const;
};

// The plain frames of a suite (sweep "none"), scene files first (sorted by name), then the
// random ones by index. Throws Error naming the file and field of a bad scene, or an empty
// suite.
std::vector<FrameSpec> SuiteFrames(const SuiteSpec& suite);

// "plain" for sweep none, else "<sweep>_<value>/<scene>" (value with up to 4 decimals).
std::string FrameDirName(const FrameSpec& frame);

// ---- Illumination sweeps (issue 6): one lighting axis at a time --------------------------

// Axis names as in RESULTS_SCHEMA.md: exposure, color_temperature, lamps, lamp_intensity,
// sun, sun_intensity, floor_gloss, noise. Their mapping onto scene fields:
//   exposure          lighting.exposure = scene's exposure * value        (0.1 .. 4, log)
//   color_temperature lighting.color_temperature_k = value (K)            (2500 .. 9000)
//   lamps             value 0: geometry.lamps.enabled=false; else enabled,
//                     geometry.lamps.spacing_m = length_m / value, first_m = spacing / 2
//   lamp_intensity    lighting.lamp_intensity = scene's * value
//   sun               lighting.sun.enabled = value != 0
//   sun_intensity     lighting.sun.enabled = true,
//                     lighting.sun.intensity = scene's * value (a scene without sun has
//                     the field's default 3)
//   floor_gloss       materials.floor.gloss = value                        (0 .. 1)
//   noise             effects.shot_noise = value
struct Sweep {
  SweepAxis axis = SweepAxis::kNone;
  std::vector<double> values;
};
// The sweeps: exposure 0.1..4 (7 log steps), colour temperature 2500..9000 K,
// lamps 0..8, lamp strength 0.25..4, sun off/on, sun strength 0.25..4, floor gloss 0..1,
// noise 0..0.08. `quick`: 3 values per axis.
std::vector<Sweep> DefaultSweeps(bool quick);
// The --set assignments that put `value` of `axis` on a normalized scene. Throws Error for an
// unknown axis (listing the valid ones) or a value the scene field cannot take.
std::vector<std::string> SweepOverrides(SweepAxis axis, double value,
                                        const nlohmann::json& normalized_scene);
// Each base frame at each value of the sweep (base frames' sweep must be "none").
std::vector<FrameSpec> ExpandSweep(const std::vector<FrameSpec>& base, const Sweep& sweep);

// Whether sweeping `axis` can change the image of a normalized scene; a sweep over a scene
// where it cannot is a flat curve that measures nothing. scenegen answers from the typed
// scene (scenegen/scene/scene_facts.h):
//   sun, sun_intensity  SunCanEnter: a window whose wall faces the scene's own sun azimuth
//                       (the sweeps switch the sun on and scale it, they do not move it).
//   lamp_intensity      geometry.lamps.enabled (it scales the lamps' light only).
//   every other axis    always (exposure, colour temperature, lamp count, floor gloss and
//                       noise act on every lit corridor).
// Throws Error for kNone.
bool SweepActsOn(SweepAxis axis, const nlohmann::json& normalized_scene);

// The base frames of one sweep axis: the first `max_scenes` frames of `plain` (all of them
// when max_scenes < 0) on which the axis acts (SweepActsOn), in suite order. So every axis
// sweeps the same number of scenes where the suite has enough of them, each a scene where
// the axis changes the image: with the default suite the sun axes sweep sunlight (its only
// scene with windows) whatever the first scenes are. Empty when no frame of `plain` is
// acted on (the caller says so and leaves the axis out). `plain` frames must be unswept.
std::vector<FrameSpec> SweepBaseFrames(SweepAxis axis,
                                       const std::vector<FrameSpec>& plain, int max_scenes);

// ---- Rendered frames ----------------------------------------------------------------------

struct PreparedFrame {
  FrameSpec spec;
  std::filesystem::path dir;  // the frame's folder
  cv::Mat image;              // CV_8UC3 BGR
  scenegen::GroundTruth gt;
  bool reused = false;
};

// Renders each frame once or reuses its folder (rule above); with an empty frames_dir every
// frame is rendered in memory and nothing is written (PreparedFrame::dir empty). `renderer` is created on the
// first frame that needs rendering (an OSMesa context costs ~50 ms), so a fully rendered
// folder runs without GL.
class FramePreparer {
 public:
  explicit FramePreparer(std::filesystem::path frames_dir);  // empty: in memory only
  ~FramePreparer();
  PreparedFrame Prepare(const FrameSpec& frame);
  // GL_RENDERER when a frame was rendered in this run, else "" (all reused).
  std::string GlRenderer() const;

 private:
  std::filesystem::path frames_dir_;
  std::unique_ptr<scenegen::Renderer> renderer_;
};

// Reads a frame folder's image.png and gt.json; throws Error naming the file.
PreparedFrame ReadFrameFolder(const FrameSpec& frame, const std::filesystem::path& dir);

}  // namespace lineseg::eval
