// Frames per second of scenegen's Renderer::Render (GL pass + readback + camera effects)
// at the paper's 384x288, on the hand-built test corridor (floor, ceiling, two walls, an
// end wall, 6 doors, 4 lamps). One GL context for the whole run, as `lineseg render` uses.
// Run: build/release/bench/render_bench   (the "fps" counter is frames per second of wall
// time; the CPU column is the CPU time of the whole process, llvmpipe's threads included,
// which is what to compare on a shared, loaded machine).
#include <benchmark/benchmark.h>

#include "scenegen/render/renderer.h"
#include "scenegen/testing/test_worlds.h"

namespace {

using namespace lineseg::scenegen;

Renderer& SharedRenderer() {
  static Renderer renderer;
  return renderer;
}

void RenderCorridor(benchmark::State& state, bool sun, bool camera_effects) {
  testing::CorridorOptions options;
  options.sun = sun;
  const World world = testing::MakeCorridor(options);
  const Camera camera = testing::CorridorCamera(384, 288);
  CameraEffects effects;
  if (camera_effects) {
    effects.shot_noise = 0.02f;
    effects.read_noise = 0.01f;
    effects.vignetting = 0.2f;
    effects.blur_sigma_px = 0.6f;
    effects.jpeg_quality = 90;
  }
  Renderer& renderer = SharedRenderer();
  for (auto _ : state) {
    effects.noise_seed = static_cast<uint64_t>(state.iterations());
    RenderedView view = renderer.Render(world, camera, effects);
    benchmark::DoNotOptimize(view.image.data);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
  state.SetLabel(renderer.GlRenderer());
}

// Plain effects (gamma + quantization only).
void BM_RenderCorridor(benchmark::State& state) { RenderCorridor(state, false, false); }
// Every camera effect on: noise, vignetting, blur, JPEG round trip.
void BM_RenderCorridorAllEffects(benchmark::State& state) { RenderCorridor(state, false, true); }
// Sunlight through a window: adds the shadow-map pass.
void BM_RenderCorridorSun(benchmark::State& state) { RenderCorridor(state, true, false); }

// Camera effects alone on a 384x288 radiance image.
void BM_ApplyCameraEffects(benchmark::State& state) {
  cv::Mat radiance(288, 384, CV_32FC3, cv::Scalar(0.2f, 0.3f, 0.4f));
  CameraEffects effects;
  effects.shot_noise = 0.02f;
  effects.read_noise = 0.01f;
  effects.vignetting = 0.2f;
  effects.blur_sigma_px = 0.6f;
  effects.jpeg_quality = 90;
  for (auto _ : state) {
    cv::Mat image = ApplyCameraEffects(radiance, effects);
    benchmark::DoNotOptimize(image.data);
  }
}

BENCHMARK(BM_RenderCorridor)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_RenderCorridorAllEffects)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_RenderCorridorSun)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_ApplyCameraEffects)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
