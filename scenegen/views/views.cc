#include "scenegen/views/views.h"

#include "core/error.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "scenegen/groundtruth/groundtruth.h"

namespace lineseg::scenegen {
namespace {

LoadedScene Finish(nlohmann::json raw, const std::string& name, const std::string& where,
                   const std::vector<std::string>& overrides) {
  nlohmann::json normalized = NormalizeSceneJson(raw, where);
  for (const std::string& o : overrides) {
    try {
      ApplyOverride(&normalized, o);
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
  }
  LoadedScene out;
  out.scene = SceneFromJson(normalized, name, where);
  out.json = NormalizeSceneJson(normalized, where);
  return out;
}

}  // namespace

LoadedScene LoadSceneFile(const std::filesystem::path& path,
                          const std::vector<std::string>& overrides) {
  return Finish(ReadJsonFile(path), path.stem().string(), path.string(), overrides);
}

LoadedScene LoadRandomScene(uint64_t seed, int index, const std::vector<std::string>& overrides) {
  const std::string name = RandomSceneName(seed, index);
  return Finish(RandomSceneJson(seed, index), name, name, overrides);
}

SceneView RenderSceneView(Renderer& renderer, const Scene& scene) {
  const World world = BuildWorld(scene);
  const Camera camera = MakeCamera(scene);
  SceneView view;
  view.rendered = renderer.Render(world, camera, MakeEffects(scene));
  view.gt = ComputeGroundTruth(world, camera);
  view.gt.lighting = EffectiveLighting(scene);
  return view;
}

void WriteSceneView(const std::filesystem::path& dir, const SceneView& view,
                    const nlohmann::json& scene_json) {
  WriteImage(dir / "image.png", view.rendered.image);
  WriteImage(dir / "ids.png", view.rendered.ids);
  WriteGroundTruth(dir / "gt.json", view.gt);
  WriteJsonFile(dir / "scene.json", scene_json);
}

}  // namespace lineseg::scenegen
