#include "scenegen/views/views.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/parallel_for_each.h"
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

RenderRunStats RenderScenesToFolder(const std::vector<LoadedScene>& scenes,
                                    const std::filesystem::path& out_dir, int jobs,
                                    const std::function<void(size_t)>& progress) {
  using Clock = std::chrono::steady_clock;
  RenderRunStats stats;
  if (jobs <= 0) jobs = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  stats.workers = std::max(1, std::min<int>(jobs, static_cast<int>(scenes.size())));
  PreferOneRasterThreadPerContext(stats.workers);  // before any context is made
  const auto t_start = Clock::now();
  std::mutex mutex;
  size_t done = 0;
  ParallelForEachIndex(
      scenes.size(), stats.workers,
      [&] {
        auto renderer = std::make_unique<Renderer>();  // this thread's context
        std::lock_guard<std::mutex> lock(mutex);
        if (stats.gl_renderer.empty()) stats.gl_renderer = renderer->GlRenderer();
        return renderer;
      },
      [&](std::unique_ptr<Renderer>& renderer, size_t i) {
        const auto t0 = Clock::now();
        const SceneView view = RenderSceneView(*renderer, scenes[i].scene);
        const double s = std::chrono::duration<double>(Clock::now() - t0).count();
        WriteSceneView(out_dir / scenes[i].scene.name, view, scenes[i].json);
        std::lock_guard<std::mutex> lock(mutex);
        stats.compute_s += s;
        ++done;
        if (progress) progress(done);
      });
  stats.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  return stats;
}

}  // namespace lineseg::scenegen
