#include "eval/suite/frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.h"
#include "core/file_io.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "scenegen/groundtruth/groundtruth.h"
#include "scenegen/render/render_version.h"
#include "scenegen/render/renderer.h"
#include "scenegen/scene/scene.h"
#include "scenegen/scene/scene_facts.h"

namespace lineseg::eval {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string FormatValue(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.4f", v);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

// Applies the overrides in order and normalizes again; checks the geometry by converting.
Json WithOverrides(Json normalized, const std::vector<std::string>& overrides,
                   const std::string& name, const std::string& where) {
  for (const std::string& o : overrides) {
    scenegen::ApplyOverride(&normalized, o);
    normalized = scenegen::NormalizeSceneJson(normalized, where);
  }
  scenegen::SceneFromJson(normalized, name, where);  // throws on impossible geometry
  return normalized;
}

struct AxisName {
  SweepAxis axis;
  const char* name;
};
constexpr AxisName kAxisNames[] = {
    {SweepAxis::kNone, "none"},
    {SweepAxis::kExposure, "exposure"},
    {SweepAxis::kColorTemperature, "color_temperature"},
    {SweepAxis::kLamps, "lamps"},
    {SweepAxis::kLampIntensity, "lamp_intensity"},
    {SweepAxis::kSun, "sun"},
    {SweepAxis::kSunIntensity, "sun_intensity"},
    {SweepAxis::kFloorGloss, "floor_gloss"},
    {SweepAxis::kNoise, "noise"},
};

}  // namespace

const char* SweepAxisName(SweepAxis axis) {
  for (const AxisName& a : kAxisNames)
    if (a.axis == axis) return a.name;
  return "?";
}

SweepAxis ParseSweepAxis(const std::string& name) {
  std::string valid;
  for (const SweepAxis a : SweepAxes()) {
    if (name == SweepAxisName(a)) return a;
    valid += (valid.empty() ? "" : ", ") + std::string(SweepAxisName(a));
  }
  throw Error("unknown sweep axis '" + name + "' (valid: " + valid + ")");
}

const std::vector<SweepAxis>& SweepAxes() {
  static const std::vector<SweepAxis> axes = [] {
    std::vector<SweepAxis> v;
    for (const AxisName& a : kAxisNames)
      if (a.axis != SweepAxis::kNone) v.push_back(a.axis);
    return v;
  }();
  return axes;
}

bool SuiteSpec::Check(std::string* error) const {
  if (random_count < 0) {
    if (error) *error = "random scene count must be >= 0, got " + std::to_string(random_count);
    return false;
  }
  if (scenes_dir.empty() && random_count == 0) {
    if (error) *error = "empty suite: give a scenes folder or a number of random scenes";
    return false;
  }
  return true;
}

std::vector<FrameSpec> SuiteFrames(const SuiteSpec& suite) {
  std::string error;
  if (!suite.Check(&error)) throw Error(error);
  std::vector<FrameSpec> frames;
  if (!suite.scenes_dir.empty()) {
    if (!fs::is_directory(suite.scenes_dir))
      throw Error(suite.scenes_dir.string() + ": not a folder of scene JSON files");
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(suite.scenes_dir))
      if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty() && suite.random_count == 0)
      throw Error(suite.scenes_dir.string() + ": no *.json scene files");
    for (const fs::path& f : files) {
      FrameSpec frame;
      frame.scene = f.stem().string();
      const Json normalized = scenegen::NormalizeSceneJson(ReadJsonFile(f), f.string());
      frame.scene_json = WithOverrides(normalized, suite.overrides, frame.scene, f.string());
      frames.push_back(std::move(frame));
    }
  }
  // Random frames keep their recipe, not their scene (made and checked here once, then
  // made again when needed): memory stays flat in the number of frames.
  const auto overrides = std::make_shared<const std::vector<std::string>>(suite.overrides);
  for (int i = 0; i < suite.random_count; ++i) {
    FrameSpec frame;
    frame.scene = "random_" + std::to_string(suite.random_seed) + "_" + std::to_string(i);
    frame.random = RandomSceneRecipe{suite.random_seed, i, overrides};
    frame.SceneJson();  // throws on a bad override
    frames.push_back(std::move(frame));
  }
  return frames;
}

Json FrameSpec::SceneJson() const {
  if (!scene_json.is_null()) return scene_json;
  if (!random) throw Error("frame " + scene + " has no scene");
  const Json normalized =
      scenegen::NormalizeSceneJson(scenegen::RandomSceneJson(random->seed, random->index), scene);
  static const std::vector<std::string> kNone;
  return WithOverrides(normalized, random->overrides ? *random->overrides : kNone, scene, scene);
}

std::string FrameDirName(const FrameSpec& frame) {
  if (frame.sweep == SweepAxis::kNone) return frame.scene;
  return std::string(SweepAxisName(frame.sweep)) + "_" + FormatValue(frame.sweep_value) + "/" +
         frame.scene;
}

std::vector<Sweep> DefaultSweeps(bool quick) {
  std::vector<double> exposure;
  const int n = quick ? 3 : 7;
  // Log-spaced from 0.1 to 4: 0.1 * 40^(i / (n - 1)).
  for (int i = 0; i < n; ++i) exposure.push_back(0.1 * std::pow(40.0, double(i) / (n - 1)));
  if (quick) {
    return {{SweepAxis::kExposure, exposure},
            {SweepAxis::kColorTemperature, {2500, 5000, 9000}},
            {SweepAxis::kLamps, {0, 3, 8}},
            {SweepAxis::kLampIntensity, {0.25, 1, 4}},
            {SweepAxis::kSun, {0, 1}},
            {SweepAxis::kSunIntensity, {0.25, 1, 4}},
            {SweepAxis::kFloorGloss, {0, 0.5, 1}},
            {SweepAxis::kNoise, {0, 0.03, 0.08}}};
  }
  return {{SweepAxis::kExposure, exposure},
          {SweepAxis::kColorTemperature, {2500, 3500, 4500, 5500, 6500, 7500, 9000}},
          {SweepAxis::kLamps, {0, 1, 2, 4, 6, 8}},
          {SweepAxis::kLampIntensity, {0.25, 0.5, 1, 2, 4}},
          {SweepAxis::kSun, {0, 1}},
          {SweepAxis::kSunIntensity, {0.25, 0.5, 1, 2, 4}},
          {SweepAxis::kFloorGloss, {0, 0.25, 0.5, 0.75, 1}},
          {SweepAxis::kNoise, {0, 0.01, 0.02, 0.04, 0.08}}};
}

std::vector<std::string> SweepOverrides(SweepAxis axis, double value,
                                        const Json& scene) {
  auto set = [](const std::string& key, const Json& v) { return key + "=" + v.dump(); };
  if (axis == SweepAxis::kExposure)
    return {set("lighting.exposure", scene["lighting"]["exposure"].get<double>() * value)};
  if (axis == SweepAxis::kColorTemperature) return {set("lighting.color_temperature_k", value)};
  if (axis == SweepAxis::kLamps) {
    if (value < 0 || value != std::floor(value))
      throw Error("sweep lamps: the lamp count must be a whole number >= 0, got " +
                  FormatValue(value));
    if (value == 0) return {set("geometry.lamps.enabled", false)};
    const double spacing = scene["geometry"]["length_m"].get<double>() / value;
    return {set("geometry.lamps.enabled", true), set("geometry.lamps.spacing_m", spacing),
            set("geometry.lamps.first_m", spacing / 2)};
  }
  if (axis == SweepAxis::kLampIntensity)
    return {set("lighting.lamp_intensity",
                scene["lighting"]["lamp_intensity"].get<double>() * value)};
  if (axis == SweepAxis::kSun) return {set("lighting.sun.enabled", value != 0)};
  if (axis == SweepAxis::kSunIntensity)
    return {set("lighting.sun.enabled", true),
            set("lighting.sun.intensity",
                scene["lighting"]["sun"]["intensity"].get<double>() * value)};
  if (axis == SweepAxis::kFloorGloss) return {set("materials.floor.gloss", value)};
  if (axis == SweepAxis::kNoise) return {set("effects.shot_noise", value)};
  throw Error("SweepOverrides: sweep axis '" + std::string(SweepAxisName(axis)) +
              "' has no scene fields");
}

std::vector<FrameSpec> ExpandSweep(const std::vector<FrameSpec>& base, const Sweep& sweep) {
  std::vector<FrameSpec> out;
  for (double v : sweep.values) {
    for (const FrameSpec& b : base) {
      if (b.sweep != SweepAxis::kNone)
        throw Error("ExpandSweep: frame " + b.scene + " is already swept");
      FrameSpec f = b;
      f.sweep = sweep.axis;
      f.sweep_value = v;
      const std::string where =
          b.scene + " (sweep " + SweepAxisName(sweep.axis) + "=" + FormatValue(v) + ")";
      const Json base_scene = b.SceneJson();
      f.scene_json = WithOverrides(base_scene, SweepOverrides(sweep.axis, v, base_scene), b.scene,
                                   where);
      out.push_back(std::move(f));
    }
  }
  return out;
}

bool SweepActsOn(SweepAxis axis, const Json& normalized_scene) {
  if (axis == SweepAxis::kNone) throw Error("SweepActsOn: no sweep axis");
  if (axis != SweepAxis::kLampIntensity && axis != SweepAxis::kSun &&
      axis != SweepAxis::kSunIntensity)
    return true;
  const scenegen::Scene scene = scenegen::SceneFromJson(normalized_scene, "sweep", "sweep");
  if (axis == SweepAxis::kLampIntensity) return scene.geometry.lamps;
  return scenegen::SunCanEnter(scene);
}

std::vector<FrameSpec> SweepBaseFrames(SweepAxis axis,
                                       const std::vector<FrameSpec>& plain, int max_scenes) {
  std::vector<FrameSpec> base;
  for (const FrameSpec& frame : plain) {
    if (max_scenes >= 0 && static_cast<int>(base.size()) >= max_scenes) break;
    if (frame.sweep != SweepAxis::kNone)
      throw Error("SweepBaseFrames: frame " + frame.scene + " is already swept (" +
                  SweepAxisName(frame.sweep) + ")");
    if (SweepActsOn(axis, frame.SceneJson())) base.push_back(frame);
  }
  return base;
}

FramePreparer::FramePreparer(fs::path frames_dir) : frames_dir_(std::move(frames_dir)) {}
FramePreparer::~FramePreparer() = default;

std::string FramePreparer::GlRenderer() const {
  return renderer_ ? renderer_->GlRenderer() : std::string();
}

PreparedFrame ReadFrameFolder(const FrameSpec& frame, const fs::path& dir) {
  PreparedFrame p;
  p.spec = frame;
  p.spec.scene_json = frame.SceneJson();
  p.dir = dir;
  const fs::path image = dir / "image.png";
  if (!fs::exists(image)) throw Error(image.string() + ": missing (delete the folder to re-render)");
  p.image = ToBgr8(ReadImage(image));
  p.gt = scenegen::ReadGroundTruth(dir / "gt.json");
  if (p.gt.width != p.image.cols || p.gt.height != p.image.rows)
    throw Error((dir / "gt.json").string() + ": size " + std::to_string(p.gt.width) + "x" +
                std::to_string(p.gt.height) + " differs from image.png's " +
                std::to_string(p.image.cols) + "x" + std::to_string(p.image.rows));
  p.reused = true;
  return p;
}

PreparedFrame FramePreparer::Prepare(const FrameSpec& spec) {
  // The scene once, held by the prepared frame (its spec) while the frame is evaluated.
  FrameSpec frame = spec;
  frame.scene_json = spec.SceneJson();
  const bool store = !frames_dir_.empty();
  const fs::path dir = store ? frames_dir_ / FrameDirName(frame) : fs::path();
  const fs::path scene_file = dir / "scene.json";
  const fs::path version_file = dir / "render_version.txt";
  if (store && fs::exists(scene_file)) {
    Json stored;
    bool same = false;
    try {
      // The same scene drawn by the same renderer (render_version.h).
      stored = ParseJson(ReadFile(scene_file), scene_file.string());
      same = stored == frame.scene_json && fs::exists(version_file) &&
             ReadFile(version_file) == scenegen::kRenderVersion;
    } catch (const std::exception&) {
      same = false;  // unreadable: render again
    }
    if (same) return ReadFrameFolder(frame, dir);
  }
  if (!renderer_) {
    // One OSMesa context per preparer, made in the thread that renders with it (each
    // Render makes it current there); Renderer creates contexts one at a time.
    renderer_ = std::make_unique<scenegen::Renderer>();
  }
  const scenegen::Scene scene =
      scenegen::SceneFromJson(frame.scene_json, frame.scene, frame.scene);
  const scenegen::World world = scenegen::BuildWorld(scene);
  const scenegen::Camera camera = scenegen::MakeCamera(scene);
  const scenegen::RenderedView view =
      renderer_->Render(world, camera, scenegen::MakeEffects(scene));
  scenegen::GroundTruth gt = scenegen::ComputeGroundTruth(world, camera);
  gt.lighting = scenegen::EffectiveLighting(scene);
  PreparedFrame p;
  p.spec = frame;
  p.dir = dir;
  p.image = view.image;
  if (!store) {
    p.gt = std::move(gt);
    return p;
  }
  fs::create_directories(dir);
  // scene.json last: a folder is only reused once all its files are complete.
  fs::remove(scene_file);
  WriteImage(dir / "image.png", view.image);
  WriteImage(dir / "ids.png", view.ids);
  scenegen::WriteGroundTruth(dir / "gt.json", gt);
  WriteFileAtomic(version_file, scenegen::kRenderVersion);
  WriteJsonFile(scene_file, frame.scene_json);
  p.gt = std::move(gt);
  return p;
}

}  // namespace lineseg::eval
