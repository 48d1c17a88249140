#pragma once
// Golden regressions: the expected accuracy of a method on a suite, per scene, as diffable
// text, and the gate that compares a fresh evaluation with it.
//
// File golden/<suite>/<method>.json, schema "lineseg.golden/2"; the top-level keys in this
// order, the keys below them sorted:
//   { "schema": "lineseg.golden/2",
//     "producer": {"program": "lineseg", "version": "0.1.0"},
//     "suite": "default", "method": "paper",
//     "suite_definition": {"scenes": "scenes", "random_count": 0, "random_seed": 1},
//     "params": {...every option of the method, as its segmentations record them...},
//     "scoring": {"min_object_area_px2": 200, "line_max_distance_px": 2, ...},
//     "scenes": { "plain": { "metrics": {"all.mean_iou": 0.81, "door.mean_iou": ..,
//                                        "lines.recall": .., ...} } } }
// Metrics are rounded to 4 decimals (the gate's tolerances are 100x coarser). No timing:
// a regression file holds what the gate compares and what produced it (lineseg bench
// measures speed). lineseg.golden/1 files are refused with a message to re-earn them.
//
// The gate (CheckGolden): a metric FELL when fresh < golden - tolerance; a scene of the
// golden that is no longer evaluated, or a metric it no longer has, fails as well. The
// suite mean of each metric (over the scenes both share) falls when it drops by more than
// the mean tolerance. Rises beyond the tolerances pass and are reported as a stale golden.

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/suite/frames.h"
#include "eval/suite/suite_eval.h"

namespace lineseg::eval {

inline constexpr const char* kGoldenSchema = "lineseg.golden/2";

// The named suites of golden/: "default" = every scene of scenes/, "seeds" = a fixed set of
// procedural corridors (RandomSceneJson(seed 7, 0..5)).
struct GoldenSuite {
  std::string name;
  std::string scenes_subdir;  // relative to the source tree; "" for none
  int random_count = 0;
  uint64_t random_seed = 1;
};
const std::vector<GoldenSuite>& GoldenSuites();
// Throws Error listing the valid names.
const GoldenSuite& FindGoldenSuite(const std::string& name);
SuiteSpec SuiteSpecOf(const GoldenSuite& suite, const std::filesystem::path& source_dir);
// The methods with goldens.
const std::vector<std::string>& GoldenMethods();

// Why these tolerances. The frames are rendered by llvmpipe, whose rasterisation and
// floating-point shading may differ by a few grey levels per pixel across CPUs (SIMD
// width, FMA) and Mesa versions; a few levels move a Canny edge pixel here and there, so
// a line endpoint shifts by a pixel or a short segment appears or vanishes, and a region
// boundary moves with it: on a 384x288 frame that changes a large object's IoU by about
// 0.01 and a small one's (a far door) by up to a few hundredths. On one machine the
// evaluation is bit-for-bit repeatable (fixed seeds, deterministic methods), so these
// tolerances only absorb machine-to-machine drift, not run-to-run noise.
struct GoldenTolerance {
  // Per scene and metric (IoU, recall, precision are in [0, 1]).
  double per_scene = 0.04;
  // Suite mean per metric: the per-pixel jitter of different scenes averages out, while a
  // real regression moves many scenes the same way.
  double suite_mean = 0.015;
};

struct Golden {
  std::string producer_version;  // lineseg's version that produced it (core/version.h)
  std::string suite, method;
  nlohmann::json suite_definition, params, scoring;
  // scene -> metric -> value
  std::map<std::string, std::map<std::string, double>> metrics;
  // Fresh evaluations only (never written): the median total ms per scene, printed by
  // `lineseg golden check` beside the verdict and never compared.
  std::map<std::string, double> ms_total;
};

// The gated metrics of one method's frame results: "<class>.mean_iou" for each class with
// scored objects (floor, ceiling, wall, door, all), "all.covering", "all.recall_50", and
// "lines.recall", "lines.precision" for methods with lines, and "semantic.<class>.iou" for
// each of floor, ceiling, wall, door the frame shows when the method classes its regions
// (eval/metrics/semantic_metrics.h).
std::map<std::string, double> GatedMetrics(const MethodFrameResult& result);

Golden MakeGolden(const SuiteResult& result, const std::string& method, const GoldenSuite& suite,
                  const EvalOptions& options);
nlohmann::ordered_json GoldenToJson(const Golden& golden);
// Throws Error naming `where` (the file) for another schema or a malformed field. With
// read_v1 (`lineseg golden update` only, to show what changes), a lineseg.golden/1 file is
// read too: its metrics and parameters, without a producer.
Golden GoldenFromJson(const nlohmann::json& j, const std::string& where, bool read_v1 = false);
// A golden without scenes is refused. ReadGolden also refuses a file whose suite and method
// fields disagree with its place, <suite>/<method>.json.
Golden ReadGolden(const std::filesystem::path& path, bool read_v1 = false);
std::filesystem::path GoldenPath(const std::filesystem::path& golden_dir, const std::string& suite,
                                 const std::string& method);

struct MetricChange {
  std::string scene;  // "(suite mean)" for the mean
  std::string metric;
  double golden = 0, fresh = 0;
  double tolerance = 0;
};

struct GoldenCheck {
  std::vector<MetricChange> fell, improved;
  std::vector<std::string> missing;     // "scene" or "scene metric" no longer evaluated
  std::vector<std::string> new_scenes;  // evaluated but not in the golden (not gated)
  bool params_differ = false;
  // Where they differ: "params.edges.high_threshold: 60.0 -> 400", "params.x.y (not in the
  // golden)", ...
  std::vector<std::string> differing_params;
  bool Passed() const { return fell.empty() && missing.empty(); }
};

GoldenCheck CheckGolden(const Golden& golden, const Golden& fresh, const GoldenTolerance& tol);
// The report: a table of what fell (scene, metric, golden, now, drop, tolerance), what is
// missing, and a note when improvements make the golden stale.
std::string FormatGoldenCheck(const Golden& golden, const GoldenCheck& check);

// Every changed value, one line "scene metric: old -> new (delta)", plus added and removed
// scenes. "" when nothing changed. `old_golden` may be null (no golden yet).
std::string DiffGoldens(const Golden* old_golden, const Golden& fresh);
// Scenes of `fresh` that `old_golden` has not seen (all of them when it is null).
std::vector<std::string> NewScenes(const Golden* old_golden, const Golden& fresh);

// Writes every file to a temporary sibling first and renames them only when all are
// written, so an error leaves every old golden in place.
void WriteGoldensAtomically(const std::vector<std::pair<std::filesystem::path, Golden>>& files);

}  // namespace lineseg::eval
