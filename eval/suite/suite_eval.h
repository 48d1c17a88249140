#pragma once
// `lineseg eval`: every method on exactly the same frames, scored against the frames' exact
// ground truth, written as lineseg.results/1 (eval/RESULTS_SCHEMA.md).
//
// Per frame and method: the segmentation (run `repeats` times; the LAST run's output is
// scored, all runs' times give the medians — the methods are deterministic, so every run
// gives the same output), region scores against gt.json's objects (eval/metrics/
// region_metrics.h: Hungarian matching on exact polygons, objects below
// min_object_area_px2 excluded and counted) and line scores against gt.json's lines
// (eval/metrics/line_metrics.h, 2 px / 5 deg).

#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "eval/metrics/line_metrics.h"
#include "eval/metrics/region_metrics.h"
#include "eval/metrics/semantic_metrics.h"
#include "eval/oracle/frame_oracle.h"
#include "eval/suite/frames.h"
#include "eval/suite/method_params.h"
#include "scenegen/groundtruth/gt_io.h"
#include "segmenter/pipeline/pipeline.h"

namespace lineseg::eval {

inline constexpr const char* kResultsSchema = "lineseg.results/3";
// The classes of a results row; "all" = every scored object of the frame.
inline const std::vector<std::string> kResultClasses = {"floor", "ceiling", "wall", "door",
                                                        "all"};

struct EvalOptions {
  std::vector<std::string> methods = {"paper", "issa"};
  MethodParams params;
  RegionMetricOptions regions;
  SemanticMetricOptions semantic;  // min_object_area_px2 follows `regions`
  LineMatchOptions lines;
  // Runs per frame and method for the timing medians (>= 1).
  int repeats = 1;
  // Write each method's segmentation of each frame to OUT/segmentations/<frame>/<method>.json
  // and reference it from results.json (the report's gallery needs them).
  bool write_segmentations = true;
  // Where the IoU is lost (eval/oracle/): per frame, method and class the oracle ceilings
  // of the method's faces and the loss decomposition of its regions. `oracle_sweeps`:
  // also on the frames of a sweep (else only on sweep "none").
  bool oracle = false;
  bool oracle_sweeps = true;
  // The Manhattan frame that classes the regions uses the frame's own intrinsics (gt.json's
  // K, FrameCamera), as `lineseg segment --camera` would; false: the methods estimate the
  // focal length as on a photograph without calibration (`lineseg eval --estimate-camera`).
  bool ground_truth_camera = true;
  bool Check(std::string* error) const;
};

// The intrinsics of a rendered frame: fx, fy, cx, cy of gt.json's K.
CameraIntrinsics FrameCamera(const scenegen::GroundTruth& gt);
// RunMethod on a prepared frame, with FrameCamera(gt) when options.ground_truth_camera.
Segmentation RunMethodOnFrame(const std::string& method, const cv::Mat& bgr,
                              const scenegen::GroundTruth& gt, const EvalOptions& options);

struct MethodFrameResult {
  RegionScores regions;
  // One per kResultClasses: regions.classes' and regions.all (for "all"), the metrics of a
  // results row (RESULTS_SCHEMA.md).
  std::map<std::string, ClassScore> classes;
  bool has_lines = true;
  LineScores lines;
  int n_regions = 0, n_lines = 0;
  std::map<std::string, double> timing_ms;  // total, preprocess, ... (medians)
  std::string segmentation_file;           // relative to the output folder, or ""
  std::optional<FrameOracle> oracle;       // when EvalOptions::oracle applied to the frame
  // Class scores (eval/metrics/semantic_metrics.h) when the method labelled any region.
  std::optional<SemanticScores> semantics;
};

struct FrameResult {
  FrameSpec spec;
  std::string image, gt;  // paths relative to the output folder (or absolute)
  nlohmann::json lighting;
  std::map<std::string, MethodFrameResult> methods;
};

struct SuiteResult {
  std::string suite;
  bool oracle = false;  // EvalOptions::oracle  // a label, e.g. the scenes folder
  std::vector<std::string> methods;
  std::map<std::string, nlohmann::json> params;  // method -> every option in effect
  nlohmann::json software;
  std::vector<FrameResult> frames;
};

// Scores one segmentation against one ground truth (pure; used by EvaluateFrames and by
// `lineseg eval frame`).
MethodFrameResult ScoreSegmentation(const scenegen::GroundTruth& gt, const Segmentation& s,
                                    bool has_lines, const EvalOptions& options);

// Prepares one frame (FramePreparer: rendered or reused, in memory when the preparer has no
// folder), runs `methods` on it and scores them. timing_ms holds the medians over the
// repeats of every stage's wall time and "cpu_total", the thread CPU time of the method
// (CLOCK_THREAD_CPUTIME_ID). Image/gt paths (relative to out_dir) only for a stored frame.
FrameResult EvaluateFrame(FramePreparer& preparer, const FrameSpec& spec,
                          const std::vector<std::string>& methods, const EvalOptions& options,
                          const std::filesystem::path& out_dir);
// out_dir/segmentations/<FrameDirName>/<method, ':' as '_'>.json
std::filesystem::path SegmentationFile(const std::filesystem::path& out_dir,
                                       const FrameSpec& frame, const std::string& method);

// Prepares (renders or reuses) every frame into `frames_dir` (empty: in memory), runs every method on it and
// scores it. Segmentation files go to out_dir/segmentations when asked. `progress` (may be
// empty) is called after each frame. Throws Error on bad options or input.
SuiteResult EvaluateFrames(const std::vector<FrameSpec>& frames,
                           const std::filesystem::path& frames_dir,
                           const std::filesystem::path& out_dir, const EvalOptions& options,
                           const std::function<void(int, int)>& progress = {});

// The results files of an in-memory result (the same code as the streamed run: each frame
// and method becomes a record, eval/suite/records.h, and the files are made from those).
nlohmann::json ResultsToJson(const SuiteResult& result);
std::string ResultsToCsv(const SuiteResult& result);
// Per method: mean IoU per class (over frames where the class has objects), line recall /
// precision (length-weighted over frames), median ms.
std::string FormatSummaryTable(const SuiteResult& result);


}  // namespace lineseg::eval
