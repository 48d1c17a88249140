// lineseg eval: scores methods against ground truth.
//   lineseg eval --suite scenes/ [--random N --seed S] --methods paper,issa --out DIR
//                [--repeats R] [--scene-set key=value]... [--params FILE]
//                [--set [method:]section.option=value]... [--sweep AXIS [--quick]]
//                [--frames DIR] [--oracle]   (method options: cli/option_grammar.h)
//                [--jobs N] [--shard i/N] [--resume] [--keep-frames] [--keep-segmentations]
//   lineseg eval merge DIR... --out DIR
//   lineseg eval frame --gt gt.json --segmentation seg.json [--lines]
//   lineseg eval lines --dataset DIR --lines lsd,edlines,fld,houghp [--out DIR]
//   lineseg eval vp --dataset DIR [--method M] [--lines SRC] [--uncalibrated] [--out DIR]
#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "cli/commands.h"
#include "cli/flags.h"
#include "cli/option_grammar.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/json_io.h"
#include "core/progress.h"
#include "core/polygon_ops.h"
#include "eval/datasets/line_dataset.h"
#include "eval/line_eval/line_eval.h"
#include "eval/suite/stream_eval.h"
#include "eval/suite/suite_eval.h"
#include "eval/vp_eval/vp_eval.h"
#include "scenegen/render/renderer.h"
#include "segmenter/pipeline/options_io.h"
#include "segmenter/pipeline/segmentation_io.h"

namespace lineseg::cli {
namespace {

namespace fs = std::filesystem;

int RunEvalLines(const std::string& dataset_dir, const std::string& sources,
                 const std::string& out_dir, const LineEvalOptions& base, bool quiet) {
  LineEvalOptions options = base;
  options.sources = SplitCommas(sources);
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (!out_dir.empty()) EnsureWritableDirectory(out_dir);
  const std::vector<LineDatasetImage> dataset = ReadLineDataset(dataset_dir);
  // One thread: timings compare detectors, not how well each one parallelises.
  cv::setNumThreads(1);
  Progress progress("image", static_cast<int>(dataset.size()), !quiet && ProgressWanted());
  const LineEvalResult result = EvaluateLineSources(
      dataset, options, [&](int done, int) { progress.Set(done); });
  progress.Finish();
  for (const std::string& f : result.failures) {
    std::fprintf(stderr, "lineseg eval lines: error: %s\n", f.c_str());
  }
  std::printf("%s", FormatLineEvalTable(result).c_str());
  if (!out_dir.empty()) {
    WriteJsonFile(fs::path(out_dir) / "lines_results.json",
                  LineEvalToJson(result, options, fs::absolute(dataset_dir).string()));
    WriteFileAtomic(fs::path(out_dir) / "lines_results.csv", LineEvalToCsv(result));
    std::printf("wrote %s and %s\n", (fs::path(out_dir) / "lines_results.json").c_str(),
                (fs::path(out_dir) / "lines_results.csv").c_str());
  }
  if (!result.failures.empty()) {
    std::fprintf(stderr, "lineseg eval lines: %zu of %zu images failed\n",
                 result.failures.size(), dataset.size());
    return 1;
  }
  return 0;
}

int RunEvalVp(const std::string& dataset_dir, const std::string& out_dir,
              const VpEvalOptions& options, bool quiet) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (!out_dir.empty()) EnsureWritableDirectory(out_dir);
  const std::vector<VpDatasetImage> dataset = ReadVpDataset(dataset_dir);
  cv::setNumThreads(1);  // times of one thread, as in `eval lines`
  Progress progress("image", static_cast<int>(dataset.size()), !quiet && ProgressWanted());
  const VpEvalResult result = EvaluateVanishingPoints(
      dataset, options, [&](int done, int) { progress.Set(done); });
  progress.Finish();
  std::printf("%s", FormatVpEvalTable(result, options).c_str());
  if (!out_dir.empty()) {
    const fs::path json = fs::path(out_dir) / "vp_results.json";
    const fs::path csv = fs::path(out_dir) / "vp_results.csv";
    WriteJsonFile(json, VpEvalToJson(result, options, fs::absolute(dataset_dir).string()));
    WriteFileAtomic(csv, VpEvalToCsv(result));
    std::printf("wrote %s and %s\n", json.c_str(), csv.c_str());
  }
  return 0;
}

struct SuiteArgs {
  std::string scenes_dir, out_dir, frames_dir, methods = "lineseg,paper,issa", sweep;
  int random_count = 0;
  uint64_t seed = 1;
  std::vector<std::string> overrides;  // --scene-set
  MethodOptionFlags option_flags;      // --params, --set
  bool quick = false, quiet = false, no_segmentations = false;
  // Issue 15: the streamed run (eval/suite/stream_eval.h).
  int jobs = 1;
  std::string shard = "0/1";
  bool resume = false, keep_frames = false, keep_segmentations = false;
  eval::EvalOptions options;
};

int RunEvalSuite(SuiteArgs args) {
  eval::EvalOptions options = args.options;
  options.methods = SplitCommas(args.methods);
  options.params = ToMethodParams(args.option_flags, options.methods, "eval");
  options.write_segmentations = args.keep_segmentations && !args.no_segmentations;
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (args.out_dir.empty()) throw Error("--out is required");
  eval::SuiteSpec suite;
  suite.scenes_dir = args.scenes_dir;
  suite.random_count = args.random_count;
  suite.random_seed = args.seed;
  suite.overrides = args.overrides;
  std::vector<eval::FrameSpec> frames = eval::SuiteFrames(suite);
  if (!args.sweep.empty()) {
    const std::vector<eval::Sweep> sweeps = eval::DefaultSweeps(args.quick);
    std::vector<eval::FrameSpec> swept;
    // "all", or one axis (ParseSweepAxis names the valid ones).
    const bool all = args.sweep == "all";
    const eval::SweepAxis axis = all ? eval::SweepAxis::kNone : eval::ParseSweepAxis(args.sweep);
    for (const eval::Sweep& s : sweeps) {
      if (!all && s.axis != axis) continue;
      for (eval::FrameSpec& f : eval::ExpandSweep(frames, s)) swept.push_back(std::move(f));
    }
    frames = std::move(swept);
  }
  // Frames are stored (and reused) only when asked: --frames DIR or --keep-frames.
  const fs::path frames_dir = !args.frames_dir.empty() ? fs::path(args.frames_dir)
                              : args.keep_frames       ? fs::path(args.out_dir) / "frames"
                                                       : fs::path();
  // Both folders checked before either is created: a file named as --frames is refused
  // without leaving an empty output folder behind.
  for (const fs::path& dir : {fs::path(args.out_dir), frames_dir}) {
    std::error_code ec;
    if (!dir.empty() && fs::exists(dir, ec) && !fs::is_directory(dir, ec))
      throw Error("output folder " + dir.string() + " exists and is not a folder");
  }
  eval::StreamedRunOptions run;
  std::tie(run.shard, run.shards) = eval::ParseShard(args.shard);
  run.out_dir = args.out_dir;
  run.frames_dir = frames_dir;
  run.jobs = args.jobs;
  scenegen::PreferOneRasterThreadPerContext(run.jobs);
  run.resume = args.resume;
  if (!run.Check(&error)) throw Error(error);
  EnsureWritableDirectory(args.out_dir);
  if (!frames_dir.empty()) EnsureWritableDirectory(frames_dir);
  run.suite = args.scenes_dir.empty() ? "random" : args.scenes_dir;
  if (args.random_count > 0)
    run.suite += " + random " + std::to_string(args.random_count) + " seed " +
                 std::to_string(args.seed);
  cv::setNumThreads(1);  // timings compare methods, not how well each one parallelises
  Progress progress("frame", static_cast<int>(frames.size()), !args.quiet && ProgressWanted());
  run.progress = [&](int done, int) { progress.Set(done); };
  const eval::StreamedRun streamed = eval::RunStreamedEvaluation(frames, options, run);
  progress.Finish();
  if (streamed.recorded_before > 0)
    std::fprintf(stderr, "lineseg eval: resumed: %zu (frame, method) records kept, %zu evaluated now\n",
                 streamed.recorded_before, streamed.evaluated);
  const fs::path out(args.out_dir);
  const eval::SummaryReducer summary = eval::WriteResultsFromRecords(
      streamed.run, streamed.indices, {{out / "records.jsonl", out}}, out);
  std::printf("%s", summary.FormatTable().c_str());
  std::printf("wrote %s and %s\n", (out / "results.json").c_str(), (out / "results.csv").c_str());
  return 0;
}

// lineseg eval merge DIR... --out OUT (eval/suite/stream_eval.h, MergeRuns).
int RunEvalMerge(const std::vector<std::string>& dirs, const std::string& out_dir) {
  std::vector<fs::path> paths(dirs.begin(), dirs.end());
  const eval::SummaryReducer summary = eval::MergeRuns(paths, out_dir);
  std::printf("%s", summary.FormatTable().c_str());
  std::printf("merged %zu folders into %s\n", dirs.size(), out_dir.c_str());
  return 0;
}

// Refuses a polygon whose rings are not polygon boundaries (a bow tie, a zero-area ring),
// naming the file, the object and the ring.
void CheckPolygons(const MultiPolygon& mp, const std::string& where) {
  for (size_t p = 0; p < mp.size(); ++p) {
    for (size_t r = 0; r <= mp[p].holes.size(); ++r) {
      const std::string why = RingProblem(r == 0 ? mp[p].outer : mp[p].holes[r - 1]);
      if (!why.empty()) {
        throw Error(where + ".polygons[" + std::to_string(p) + "][" + std::to_string(r) +
                    "] is not a polygon ring: " + why);
      }
    }
  }
}

// Scores one segmentation file against one gt.json and prints the rows.
int RunEvalFrame(const std::string& gt_file, const std::string& segmentation_file,
                 const eval::EvalOptions& options) {
  const scenegen::GroundTruth gt = scenegen::ReadGroundTruth(gt_file);
  const Segmentation s = ReadSegmentation(segmentation_file);
  for (size_t i = 0; i < gt.objects.size(); ++i)
    CheckPolygons(gt.objects[i].polygons, gt_file + ": objects[" + std::to_string(i) + "]");
  for (size_t i = 0; i < s.regions.size(); ++i)
    CheckPolygons(s.regions[i].polygons,
                  segmentation_file + ": regions[" + std::to_string(i) + "]");
  if (s.width != gt.width || s.height != gt.height)
    throw Error(segmentation_file + ": size " + std::to_string(s.width) + "x" +
                std::to_string(s.height) + " differs from " + gt_file + "'s " +
                std::to_string(gt.width) + "x" + std::to_string(gt.height));
  const eval::MethodFrameResult r =
      eval::ScoreSegmentation(gt, s, eval::MethodHasLines(s.method), options);
  std::printf("%-8s %9s %10s %8s %9s %8s\n", "class", "n_objects", "n_excluded", "mean_iou",
              "recall_50", "covering");
  for (const std::string& c : eval::kResultClasses) {
    const ClassScore& m = r.classes.at(c);
    std::printf("%-8s %9d %10d %8.4f %9.4f %8.4f\n", c.c_str(), m.objects, m.excluded_small,
                m.mean_iou, m.recall, m.covering);
  }
  if (r.has_lines)
    std::printf("lines: recall %.4f precision %.4f F %.4f\n", r.lines.Recall(),
                r.lines.Precision(), r.lines.F());
  return 0;
}

}  // namespace

namespace {

// The flags of the suite evaluation (the verb without a subcommand) into `suite`.
void AddSuiteFlags(CLI::App* app_ptr, SuiteArgs* suite_ptr) {
  CLI::App& app = *app_ptr;
  SuiteArgs& suite = *suite_ptr;
  app.add_option("--suite", suite.scenes_dir, "folder of scene JSON files (e.g. scenes/)");
  app.add_option("--random", suite.random_count, "also N procedural corridors");
  AddSeedOption(&app, &suite.seed, "seed of the procedural corridors");
  app.add_option("--methods", suite.methods,
                 "comma-separated: paper, issa, felzenszwalb, meanshift, lines:<source>")
      ->capture_default_str();
  app.add_option("--out", suite.out_dir, "write results.json, results.csv (and segmentations/)");
  app.add_option("--frames", suite.frames_dir,
                 "render into / reuse frames from this folder (default OUT/frames)");
  app.add_option("--repeats", suite.options.repeats, "runs per frame and method (median ms)")
      ->capture_default_str();
  app.add_option("--scene-set", suite.overrides,
                 "scene override key=value for every frame (the keys of lineseg render --set, "
                 "scenes/README.md)");
  AddMethodOptionFlags(&app, &suite.option_flags, /*deprecated_param=*/true);
  app.add_option("--sweep", suite.sweep,
                 "vary one lighting axis (exposure, color_temperature, lamps, lamp_intensity, "
                 "sun, sun_intensity, floor_gloss, noise, or all)");
  app.add_flag("--quick", suite.quick, "3 values per sweep axis");
  app.add_option("--min-area", suite.options.regions.min_object_area_px2,
                 "objects below this visible area (px^2) are excluded and counted")
      ->capture_default_str();
  app.add_flag("--oracle", suite.options.oracle,
               "add where the IoU is lost: the ceilings of the method's faces and the loss "
               "decomposition of its regions (eval/README.md, \"Oracle\")");
  app.add_flag("!--estimate-camera", suite.options.ground_truth_camera,
               "estimate the focal length for the Manhattan frame as on an uncalibrated "
               "photograph (default: each rendered frame's K from gt.json)");
  app.add_flag("--no-segmentations", suite.no_segmentations,
               "do not write the segmentation files (the default; overrides --keep-segmentations)");
  app.add_flag("--keep-segmentations", suite.keep_segmentations,
               "write each method's segmentation to OUT/segmentations/<frame>/<method>.json");
  app.add_flag("--keep-frames", suite.keep_frames,
               "store the rendered frames in OUT/frames (default: in memory only; --frames "
               "DIR stores and reuses them there)");
  app.add_option("--jobs", suite.jobs, "frames evaluated in parallel (one GL context each)")
      ->capture_default_str();
  app.add_option("--shard", suite.shard,
                 "evaluate only share i of N: the frames whose index % N == i (merge the "
                 "shards' folders with `lineseg eval merge`)")
      ->capture_default_str();
  app.add_flag("--resume", suite.resume,
               "keep OUT/records.jsonl of an earlier run of the same evaluation and evaluate "
               "only the (frame, method) pairs it lacks");
  app.add_flag("--quiet", suite.quiet, "no progress on the terminal");

}

struct FrameArgs {
  std::string gt_file, segmentation_file;
  eval::EvalOptions options;
};

// `lineseg eval frame`: its flags into `args`.
CLI::App* AddFrameSubcommand(CLI::App* app, FrameArgs* args) {
  CLI::App* frame = app->add_subcommand(
      "frame", "Score one segmentation file (lineseg.segmentation/1) against one gt.json.");
  frame->add_option("--gt", args->gt_file, "ground truth (lineseg.gt/1)")->required();
  frame->add_option("--segmentation", args->segmentation_file,
                    "segmentation (lineseg.segmentation/1)")
      ->required();
  return frame;
}

// The line sources, comma-separated, for the help texts.
std::string LineSourceList() {
  std::string valid;
  for (const std::string& n : LineSourceNames()) valid += (valid.empty() ? "" : ",") + n;
  return valid;
}

struct LinesArgs {
  std::string dataset_dir, sources = "paper,lsd,edlines,fld,houghp", out_dir;
  LineEvalOptions options;
  bool quiet = false;
};

// `lineseg eval lines`: its flags into `args`.
CLI::App* AddLinesSubcommand(CLI::App* app, LinesArgs* args) {
  CLI::App* lines = app->add_subcommand(
      "lines",
      "Score line detection on a folder of NAME.jpg + NAME.lines (York Urban style): "
      "recall, precision and F by length-based coverage, and ms per image, for each line "
      "source in one run, single thread.");
  lines->add_option("--dataset", args->dataset_dir, "dataset folder (NAME.jpg + NAME.lines)")
      ->required();
  lines->add_option("--lines", args->sources, "comma-separated line sources (" + LineSourceList() + ")")
      ->capture_default_str();
  lines->add_option("--out", args->out_dir, "write lines_results.json and lines_results.csv here");
  lines->add_option("--repeats", args->options.repeats, "detector calls per image for timing (median)")
      ->capture_default_str();
  lines->add_option("--max-distance", args->options.match.max_distance_px,
                    "coverage distance tolerance, px")
      ->capture_default_str();
  lines->add_option("--max-angle", args->options.match.max_angle_deg,
                    "coverage direction tolerance, degrees")
      ->capture_default_str();
  lines->add_flag("--quiet", args->quiet, "no progress on the terminal");
  return lines;
}

struct VpArgs {
  std::string dataset, out;
  VpEvalOptions options;
  std::vector<std::string> sets;
  bool quiet = false, uncalibrated = false;
};

// `lineseg eval vp`: its flags into `args`.
CLI::App* AddVpSubcommand(CLI::App* app, VpArgs* args) {
  CLI::App* vp = app->add_subcommand(
      "vp",
      "Score the Manhattan frame on a folder of NAME.jpg + NAME.lines + NAME.vp (York Urban): "
      "angular error of each ground-truth direction to the nearest estimated one (mean, "
      "median, AA@10), and ms per image of the line stage and of the Manhattan stage.");
  vp->add_option("--dataset", args->dataset, "dataset folder (NAME.jpg + NAME.lines + NAME.vp)")
      ->required();
  vp->add_option("--method", args->options.method, "lines method (stage 1 and line source)")
      ->capture_default_str();
  vp->add_option("--lines", args->options.lines, "another line source (" + LineSourceList() + ")");
  vp->add_flag("--uncalibrated", args->uncalibrated,
               "run without the dataset's calibration (focal estimated or the fallback)");
  vp->add_option("--set", args->sets, "Manhattan option manhattan.key=value")->take_all();
  vp->add_option("--out", args->out, "write vp_results.json and vp_results.csv here");
  vp->add_flag("--quiet", args->quiet, "no progress on the terminal");
  return vp;
}

// `lineseg eval vp` after parsing: the calibration choice and the manhattan.* assignments.
int RunEvalVpArgs(VpArgs args) {
  args.options.use_calibration = !args.uncalibrated;
  PaperSegmenterOptions holder;
  holder.manhattan = args.options.manhattan;
  for (const std::string& a : args.sets) {
    if (a.rfind("manhattan.", 0) != 0) throw Error("--set " + a + ": only manhattan.* here");
    ApplyOptionAssignment(a, &holder);
  }
  args.options.manhattan = holder.manhattan;
  return RunEvalVp(args.dataset, args.out, args.options, args.quiet);
}

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
};

// `lineseg eval merge`: its arguments into `args`.
CLI::App* AddMergeSubcommand(CLI::App* app, MergeArgs* args) {
  CLI::App* merge = app->add_subcommand(
      "merge",
      "Combine the folders of shards of one evaluation (--shard i/N, each with run.json and "
      "records.jsonl) into one result, identical to the unsharded run's.");
  merge->add_option("dirs", args->dirs, "the shards' --out folders")->required();
  merge->add_option("--out", args->out, "write the merged run here")->required();
  return merge;
}

}  // namespace

int RunEval(int argc, char** argv) {
  CLI::App app{"Score methods against ground truth."};
  app.name("lineseg eval");
  app.require_subcommand(0, 1);
  SuiteArgs suite;
  AddSuiteFlags(&app, &suite);
  FrameArgs frame_args;
  CLI::App* frame = AddFrameSubcommand(&app, &frame_args);
  LinesArgs lines_args;
  CLI::App* lines = AddLinesSubcommand(&app, &lines_args);
  VpArgs vp_args;
  CLI::App* vp = AddVpSubcommand(&app, &vp_args);
  MergeArgs merge_args;
  CLI::App* merge = AddMergeSubcommand(&app, &merge_args);

  CLI11_PARSE(app, argc, argv);
  if (merge->parsed()) return RunEvalMerge(merge_args.dirs, merge_args.out);
  if (vp->parsed()) return RunEvalVpArgs(vp_args);
  if (lines->parsed()) {
    return RunEvalLines(lines_args.dataset_dir, lines_args.sources, lines_args.out_dir,
                        lines_args.options, lines_args.quiet);
  }
  if (frame->parsed()) {
    return RunEvalFrame(frame_args.gt_file, frame_args.segmentation_file, frame_args.options);
  }
  if (suite.scenes_dir.empty() && suite.random_count == 0) {
    std::fprintf(stderr, "%s", app.help().c_str());
    return 2;
  }
  return RunEvalSuite(suite);
}

}  // namespace lineseg::cli
