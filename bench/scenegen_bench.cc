// Frames per second of render + analytic ground truth over the default scene suite
// (scenes/*.json) at 384x288, in one process with one GL context, as `lineseg render` runs.
// Run: build/release/bench/scenegen_bench. BM_GroundTruth is the analytic part alone.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>

#include "scenegen/groundtruth/groundtruth.h"
#include "scenegen/views/views.h"

namespace {

using namespace lineseg::scenegen;

std::vector<Scene> DefaultSuite() {
  std::vector<std::filesystem::path> paths;
  for (const auto& e : std::filesystem::directory_iterator(std::string(LINESEG_SOURCE_DIR) + "/scenes")) {
    if (e.path().extension() == ".json") paths.push_back(e.path());
  }
  std::sort(paths.begin(), paths.end());
  std::vector<Scene> scenes;
  for (const auto& p : paths) scenes.push_back(LoadSceneFile(p, {}).scene);
  return scenes;
}

// One iteration = one view; the suite is cycled.
void BM_RenderAndGroundTruth(benchmark::State& state) {
  static Renderer renderer;
  const std::vector<Scene> scenes = DefaultSuite();
  size_t i = 0;
  for (auto _ : state) {
    SceneView view = RenderSceneView(renderer, scenes[i++ % scenes.size()]);
    benchmark::DoNotOptimize(view.gt.objects.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
  state.SetLabel(renderer.GlRenderer());
}

void BM_GroundTruth(benchmark::State& state) {
  std::vector<std::pair<World, Camera>> views;
  for (const Scene& s : DefaultSuite()) views.emplace_back(BuildWorld(s), MakeCamera(s));
  size_t i = 0;
  for (auto _ : state) {
    const auto& [world, camera] = views[i++ % views.size()];
    GroundTruth gt = ComputeGroundTruth(world, camera);
    benchmark::DoNotOptimize(gt.objects.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
}

BENCHMARK(BM_RenderAndGroundTruth)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GroundTruth)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
