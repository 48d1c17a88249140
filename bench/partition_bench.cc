// Google Benchmark of stage 6 + faces against the number of segments (issue 13): the full
// arrangement (every line across the image) and the kinetic partition (K = 2) on the seeded
// random segments of eval/speed/partition_growth.h at 640x480, 10 to 2000 segments (the
// full one up to 1000: beyond, one build takes seconds). Google Benchmark fits the
// complexity (BigO); `lineseg bench --growth` prints the fitted exponents.
//
//   build/release/bench/partition_bench [--benchmark_filter=Kinetic]
#include <benchmark/benchmark.h>

#include "eval/speed/partition_growth.h"
#include "segmenter/polygons/polygons.h"

namespace lineseg {
namespace {

constexpr int kWidth = 640, kHeight = 480;

void BuildPartition(benchmark::State& state, PartitionKind kind) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<LineSegment> segments =
      RandomGrowthSegments(n, kWidth, kHeight, 1000u + static_cast<uint32_t>(n));
  ArrangementOptions options;
  options.partition = kind;
  options.kinetic_hits = 2;
  options.full_max_segments = 0;
  int faces = 0;
  for (auto _ : state) {
    Arrangement a = BuildArrangement(segments, kWidth, kHeight, options);
    faces = static_cast<int>(BuildFaces(&a).size());
    benchmark::DoNotOptimize(faces);
  }
  state.counters["faces"] = faces;
  state.SetComplexityN(n);
}

void BM_FullArrangement(benchmark::State& state) { BuildPartition(state, PartitionKind::kFull); }
void BM_KineticPartition(benchmark::State& state) {
  BuildPartition(state, PartitionKind::kKinetic);
}

BENCHMARK(BM_FullArrangement)
    ->Arg(10)->Arg(20)->Arg(50)->Arg(100)->Arg(200)->Arg(500)->Arg(1000)
    ->Unit(benchmark::kMillisecond)->Complexity(benchmark::oAuto);
BENCHMARK(BM_KineticPartition)
    ->Arg(10)->Arg(20)->Arg(50)->Arg(100)->Arg(200)->Arg(500)->Arg(1000)->Arg(2000)
    ->Unit(benchmark::kMillisecond)->Complexity(benchmark::oAuto);

}  // namespace
}  // namespace lineseg

BENCHMARK_MAIN();
