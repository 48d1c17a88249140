// lineseg report: the illumination sweeps of issue 6 through the suite evaluation, the
// Fig. 6 panels of one scene, then reports/make_report.py -> DIR/index.html.
//   lineseg report --out DIR [--suite scenes/] [--random N --seed S]
//                  [--methods paper,issa,felzenszwalb,meanshift] [--quick]
//                  [--sweep-scenes K] [--gallery N] [--quiet]
//
// Frames: the suite's plain frames, plus every sweep of DefaultSweeps(quick) expanded over
// its axis's base frames: the first K suite frames the axis changes (eval::SweepBaseFrames;
// K = --sweep-scenes, all by default). So the sun axes sweep scenes with a window facing
// the sun even when the first scenes have none; an axis no scene responds to is left out
// with a note on stderr.
// --quick: only the first 2 plain frames (scene files sort first), K = 2, 3 values per axis
// (2 for sun). On scenes/: 2 plain + 2 scenes x 18 values (exposure, colour temperature,
// lamps, lamp strength, gloss, noise) + 2 windowed scenes (sunlight, sunlit_right) x 5 (sun,
// sun strength) = 48 frames; for
// tests.
// Layout of DIR:
//   frames/         rendered frames (reused when their scene.json matches, see frames.h)
//   eval/           results.json, results.csv (lineseg.results/2), segmentations/
//   panels/         the Fig. 6 panels of the first plain frame (paper's method)
//   plots/, index.html   written by reports/make_report.py
#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/flags.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "eval/suite/frames.h"
#include "eval/suite/suite_eval.h"
#include "scenegen/render/renderer.h"
#include "segmenter/pipeline/panels.h"
#include "segmenter/pipeline/pipeline.h"

extern char** environ;

namespace lineseg::cli {
namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string out_dir, scenes_dir, methods = "paper,issa,felzenszwalb,meanshift";
  int random_count = 0;
  uint64_t seed = 1;
  int sweep_scenes = -1;  // -1: all plain frames
  int gallery = 4;
  bool quick = false, quiet = false;
};

// The panels make_report.py takes in order: edges, thinned+chains, lines, intersections,
// faces, objects (reports/README.md, --panels).
const std::vector<std::string>& ReportPanelNames() {
  static const std::vector<std::string> names = {"edges", "chains", "lines",
                                                 "intersections", "faces", "objects"};
  return names;
}

// Runs the paper's method on `image_path` and writes its Fig. 6 panels to
// panels_dir/<name>.png; returns the six files in make_report.py's order.
std::vector<fs::path> WritePanels(const fs::path& image_path, const fs::path& panels_dir) {
  const cv::Mat image = ReadImage(image_path);
  SegmentationDebug debug;
  SegmentImage(image, PaperSegmenterOptions{}, &debug);
  fs::create_directories(panels_dir);
  std::vector<fs::path> files;
  const auto panels = RenderStagePanels(debug);
  for (const std::string& name : ReportPanelNames()) {
    bool found = false;
    for (const auto& [panel_name, panel] : panels) {
      if (panel_name != name) continue;
      files.push_back(panels_dir / (name + ".png"));
      WriteImage(files.back(), panel);
      found = true;
    }
    if (!found) throw Error("RenderStagePanels gave no '" + name + "' panel");
  }
  return files;
}

// Runs argv[0] with argv (no shell) and `extra_env` added to the environment; returns its
// exit code, or throws Error when it cannot be started or dies from a signal.
int RunProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    bool overridden = false;
    for (const std::string& x : extra_env)
      if (std::strncmp(*e, x.c_str(), x.find('=') + 1) == 0) overridden = true;
    if (!overridden) env_strings.emplace_back(*e);
  }
  for (const std::string& x : extra_env) env_strings.push_back(x);
  std::vector<char*> env;
  for (std::string& s : env_strings) env.push_back(s.data());
  env.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), env.data());
  if (rc != 0) throw Error("cannot start " + argv[0] + ": " + std::strerror(rc));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error("waitpid for " + argv[0] + ": " + std::strerror(errno));
  }
  if (WIFSIGNALED(status))
    throw Error(argv[0] + " " + argv[1] + " was killed by signal " +
                std::to_string(WTERMSIG(status)));
  return WEXITSTATUS(status);
}

int RunReportCommand(const ReportArgs& args) {
  if (args.gallery < 0 || args.gallery > 12)
    throw Error("--gallery must be in 0..12, got " + std::to_string(args.gallery));
  eval::EvalOptions options;
  options.methods = SplitCommas(args.methods);
  options.write_segmentations = args.gallery > 0;
  // Where the IoU is lost, on the plain suite (the sweeps would multiply its cost).
  options.oracle = true;
  options.oracle_sweeps = false;
  std::string error;
  if (!options.Check(&error)) throw Error("--methods: " + error);
  eval::SuiteSpec suite;
  // Neither --suite nor --random: the default suite of this source tree.
  suite.scenes_dir = args.scenes_dir.empty() && args.random_count == 0
                         ? (fs::path(LINESEG_SOURCE_DIR) / "scenes").string()
                         : args.scenes_dir;
  suite.random_count = args.random_count;
  suite.random_seed = args.seed;
  const std::vector<eval::FrameSpec> suite_frames = eval::SuiteFrames(suite);
  std::vector<eval::FrameSpec> plain = suite_frames;
  if (args.quick && plain.size() > 2) plain.resize(2);
  // Each axis sweeps the first K suite scenes it changes (SweepBaseFrames): the sun axes
  // need a window facing the sun, which the first scenes may lack.
  const int max_base = args.quick ? 2 : args.sweep_scenes;
  std::vector<eval::FrameSpec> frames = plain;
  std::vector<std::string> swept_scenes, left_out;
  for (const eval::Sweep& sweep : eval::DefaultSweeps(args.quick)) {
    const std::vector<eval::FrameSpec> base =
        eval::SweepBaseFrames(sweep.axis, suite_frames, max_base);
    if (base.empty()) left_out.push_back(sweep.axis);
    for (const eval::FrameSpec& b : base)
      if (std::find(swept_scenes.begin(), swept_scenes.end(), b.scene) == swept_scenes.end())
        swept_scenes.push_back(b.scene);
    for (eval::FrameSpec& f : eval::ExpandSweep(base, sweep)) frames.push_back(std::move(f));
  }
  if (!left_out.empty() && !args.quiet) {
    std::string axes;
    for (const std::string& a : left_out) axes += (axes.empty() ? "" : ", ") + a;
    std::fprintf(stderr,
                 "lineseg report: note: no scene of the suite is changed by the %s sweep "
                 "(the sun needs a window in a wall facing it, lamp strength needs lamps), so "
                 "it is left out\n",
                 axes.c_str());
  }

  const fs::path out(args.out_dir);
  const fs::path eval_dir = out / "eval";
  EnsureWritableDirectory(out);
  EnsureWritableDirectory(eval_dir);
  const bool progress = !args.quiet && isatty(fileno(stderr)) && !std::getenv("CI");
  if (progress)
    std::fprintf(stderr, "lineseg report: %zu frames (%zu plain, %zu scenes swept) x %zu methods\n",
                 frames.size(), plain.size(), swept_scenes.size(), options.methods.size());
  cv::setNumThreads(1);  // timings compare methods, not how well each one parallelises
  eval::SuiteResult result = eval::EvaluateFrames(
      frames, out / "frames", eval_dir, options, [&](int done, int total) {
        if (progress) std::fprintf(stderr, "\r  frame %d/%d", done, total);
        if (progress && done == total) std::fprintf(stderr, "\n");
      });
  cv::setNumThreads(-1);
  result.suite = suite.scenes_dir.empty() ? "random" : suite.scenes_dir.string();
  if (args.random_count > 0)
    result.suite += " + random " + std::to_string(args.random_count) + " seed " +
                    std::to_string(args.seed);
  if (args.quick) result.suite += " (--quick)";
  result.software["lineseg"] = LINESEG_VERSION;
  // Every frame reused: no GL context was made; make one to name the renderer anyway.
  if (result.software.value("gl_renderer", "").empty()) {
    scenegen::Renderer renderer;
    result.software["gl_renderer"] = renderer.GlRenderer();
    result.software["gl_version"] = renderer.GlVersion();
  }
  WriteJsonFile(eval_dir / "results.json", eval::ResultsToJson(result));
  WriteFileAtomic(eval_dir / "results.csv", eval::ResultsToCsv(result));
  if (!args.quiet) std::printf("%s", eval::FormatSummaryTable(result).c_str());

  const eval::FrameResult& first = result.frames.front();
  const fs::path first_image = fs::path(first.image).is_absolute()
                                   ? fs::path(first.image)
                                   : eval_dir / first.image;
  if (progress) std::fprintf(stderr, "  Fig. 6 panels of %s\n", first.spec.scene.c_str());
  const std::vector<fs::path> panels = WritePanels(first_image, out / "panels");

  std::vector<std::string> argv = {LINESEG_PYTHON,
                                   (fs::path(LINESEG_SOURCE_DIR) / "reports" / "make_report.py").string(),
                                   "--results", eval_dir.string(),
                                   "--out", out.string(),
                                   "--frames-root", eval_dir.string(),
                                   "--gallery", std::to_string(args.gallery),
                                   "--methods", args.methods,
                                   "--panels-title", "Fig. 6 stages: " + first.spec.scene,
                                   "--quiet",
                                   "--panels"};
  for (const fs::path& p : panels) argv.push_back(p.string());
  if (progress) std::fprintf(stderr, "  plots and index.html (reports/make_report.py)\n");
  const int code = RunProcess(argv, {"MPLCONFIGDIR=" + (out / ".mplconfig").string()});
  if (code != 0) {
    std::fprintf(stderr,
                 "lineseg report: error: %s %s failed with exit code %d%s; results are in %s\n",
                 argv[0].c_str(), argv[1].c_str(), code,
                 code == 3 ? " (the interpreter lacks matplotlib/numpy/jinja2)"
                 : code == 2 ? " (bad input, see its message above)"
                             : "",
                 eval_dir.c_str());
    return code == 0 ? 1 : code;
  }
  std::printf("%s\n", fs::absolute(out / "index.html").lexically_normal().c_str());
  return 0;
}

}  // namespace

int RunReport(int argc, char** argv) {
  CLI::App app{
      "Illumination sweeps of every method on the same frames, the Fig. 6 panels of one "
      "scene, plots and one HTML page (DIR/index.html)."};
  app.name("lineseg report");
  ReportArgs args;
  app.add_option("--out", args.out_dir, "report folder (frames/, eval/, panels/, plots/, index.html)")
      ->required();
  app.add_option("--suite", args.scenes_dir, "folder of scene JSON files (default: the source tree's scenes/ unless --random)");
  app.add_option("--random", args.random_count, "also N procedural corridors");
  app.add_option("--seed", args.seed, "seed of the procedural corridors")->capture_default_str();
  app.add_option("--methods", args.methods,
                 "comma-separated: paper, issa, felzenszwalb, meanshift, lines:<source>")
      ->capture_default_str();
  app.add_option("--sweep-scenes", args.sweep_scenes,
                 "sweep each lighting axis over the first K scenes it changes (default: all)");
  app.add_flag("--quick", args.quick,
               "small run for tests: the first 2 plain frames, 3 values per sweep axis");
  app.add_option("--gallery", args.gallery, "worst frames per method in the gallery (0..12)")
      ->capture_default_str();
  app.add_flag("--quiet", args.quiet, "print only the path of index.html");
  CLI11_PARSE(app, argc, argv);
  return RunReportCommand(args);
}

}  // namespace lineseg::cli
