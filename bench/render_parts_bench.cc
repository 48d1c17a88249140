// Where the time of a rendered frame goes (issue 15): render + ground truth over random
// corridors (seed 1, indices 0..39, cycled) at 384x288 in one GL context, as `lineseg
// render --random N` runs, split into its parts. Counters, ms per frame (means):
//   world     BuildWorld + MakeCamera (scene -> faces)
//   geometry  Renderer: CPU clip and triangle fans, vertex/material upload
//   shadow    the sun's shadow-map pass (random corridors rarely have a sun)
//   draw      the main GL pass to completion (llvmpipe)
//   readback  glReadPixels of radiance and ids, flip
//   effects   camera effects on the CPU
//   gt        the analytic ground truth (ComputeGroundTruth)
//   files     (BM_RenderGroundTruthFiles only) image.png, ids.png, gt.json, scene.json
// "fps" is frames per second of wall time of the whole iteration.
// Run: build/release/bench/render_parts_bench
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "scenegen/groundtruth/groundtruth.h"
#include "scenegen/views/views.h"

namespace {

using namespace lineseg::scenegen;
using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

const std::vector<LoadedScene>& RandomCorridors() {
  static const std::vector<LoadedScene> scenes = [] {
    std::vector<LoadedScene> v;
    for (int i = 0; i < 40; ++i) v.push_back(LoadRandomScene(1, i, {}));
    return v;
  }();
  return scenes;
}

void RenderParts(benchmark::State& state, bool files) {
  static Renderer renderer;
  const std::vector<LoadedScene>& scenes = RandomCorridors();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "lineseg_render_parts_bench";
  double world = 0, geometry = 0, shadow = 0, draw = 0, readback = 0, effects = 0, gt_ms = 0,
         files_ms = 0;
  size_t i = 0;
  for (auto _ : state) {
    const LoadedScene& s = scenes[i++ % scenes.size()];
    const auto t0 = Clock::now();
    const World w = BuildWorld(s.scene);
    const Camera camera = MakeCamera(s.scene);
    const auto t1 = Clock::now();
    SceneView view;
    view.rendered = renderer.Render(w, camera, MakeEffects(s.scene));
    const auto t2 = Clock::now();
    view.gt = ComputeGroundTruth(w, camera);
    view.gt.lighting = EffectiveLighting(s.scene);
    const auto t3 = Clock::now();
    if (files) WriteSceneView(dir / s.scene.name, view, s.json);
    const auto t4 = Clock::now();
    world += Ms(t0, t1);
    const RenderTiming& r = view.rendered.timing_ms;
    geometry += r.geometry;
    shadow += r.shadow;
    draw += r.draw;
    readback += r.readback;
    effects += r.effects;
    gt_ms += Ms(t2, t3);
    files_ms += Ms(t3, t4);
    benchmark::DoNotOptimize(view.gt.objects.data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["world"] = world / n;
  state.counters["geometry"] = geometry / n;
  state.counters["shadow"] = shadow / n;
  state.counters["draw"] = draw / n;
  state.counters["readback"] = readback / n;
  state.counters["effects"] = effects / n;
  state.counters["gt"] = gt_ms / n;
  if (files) state.counters["files"] = files_ms / n;
  state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.SetLabel(renderer.GlRenderer());
  std::filesystem::remove_all(dir);
}

void BM_RenderGroundTruth(benchmark::State& state) { RenderParts(state, false); }
void BM_RenderGroundTruthFiles(benchmark::State& state) { RenderParts(state, true); }

BENCHMARK(BM_RenderGroundTruth)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(200);
BENCHMARK(BM_RenderGroundTruthFiles)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(200);

}  // namespace

BENCHMARK_MAIN();
