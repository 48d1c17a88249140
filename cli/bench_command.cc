// lineseg bench FRAMES... [--size WxH|native] [--runs N] [--methods LIST] [--lines LIST]
//               [--params FILE.json] [--out FILE.json]
// Speed comparison over the same frames, one thread, all in one run (issue 4): the whole
// pipeline per method (from the decoded frame to regions) and the line stage per line
// source (from the preprocessed grey frame to segments), with cv::Canny (stage 2) as the
// reference of the line table. Medians with interquartile ranges, ratios to the paper.
#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "baselines/registry/registry.h"
#include "cli/commands.h"
#include "cli/flags.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/timer.h"
#include "eval/speed/speed_comparison.h"
#include "segmenter/edges/edges.h"
#include "segmenter/preprocess/preprocess.h"

namespace lineseg::cli {
namespace {

namespace fs = std::filesystem;
using Clock = SteadyClock;

// Image files of the arguments, sorted within each folder: files as given, folders
// expanded to their images; a folder without images but with frame folders (NAME/image.png,
// as `lineseg render` and `lineseg eval --frames` write them) expands to those.
std::vector<fs::path> FramePaths(const std::vector<std::string>& args) {
  static const std::set<std::string> kExtensions = {".jpg", ".jpeg", ".png", ".tif",
                                                    ".tiff", ".ppm", ".pgm", ".exr"};
  std::vector<fs::path> paths;
  for (const std::string& a : args) {
    if (fs::is_directory(a)) {
      std::vector<fs::path> in_dir, frame_dirs;
      for (const auto& e : fs::directory_iterator(a)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        if (e.is_regular_file() && kExtensions.count(ext)) in_dir.push_back(e.path());
        if (e.is_directory() && fs::is_regular_file(e.path() / "image.png")) {
          frame_dirs.push_back(e.path() / "image.png");
        }
      }
      if (in_dir.empty()) in_dir = std::move(frame_dirs);
      std::sort(in_dir.begin(), in_dir.end());
      if (in_dir.empty()) {
        throw Error(a + ": folder holds no images and no frame folders (NAME/image.png)");
      }
      paths.insert(paths.end(), in_dir.begin(), in_dir.end());
    } else {
      paths.emplace_back(a);
    }
  }
  return paths;
}

cv::Size ParseSize(const std::string& s) {
  if (s == "native") return cv::Size();
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x' || w < 8 ||
      h < 8 || w > 8192 || h > 8192)
    throw Error("--size " + s + ": expected WxH with 8 <= W, H <= 8192 (e.g. 384x288), or native");
  return cv::Size(w, h);
}

TimedRun FromSegmentation(const Segmentation& s, double total_ms) {
  TimedRun run;
  run.total_ms = total_ms;
  const Timing& t = s.timing_ms;
  run.stages_ms = {{"preprocess", t.preprocess}};
  const MethodEntry* method = FindMethod(s.method);
  if (method && !method->HasLines()) {
    for (const auto& [name, ms] : t.extra) run.stages_ms.emplace_back(name, ms);
  } else {
    run.stages_ms.insert(run.stages_ms.end(),
                         {{"edges", t.edges}, {"lines", t.lines},
                          {"intersections", t.intersections}, {"polygons", t.polygons},
                          {"homogeneity", t.homogeneity}, {"merge", t.merge}});
  }
  run.count = static_cast<int>(s.regions.size());
  return run;
}

}  // namespace

int RunBench(int argc, char** argv) {
  CLI::App app{
      "Compare the speed of the segmentation methods and line sources over the same frames, "
      "single thread, all in one run: medians with interquartile ranges."};
  app.name("lineseg bench");
  std::vector<std::string> inputs;
  std::string size_text = "384x288", methods_text = "lineseg,paper,issa,felzenszwalb,meanshift",
              lines_text = "paper,issa,lsd,edlines,fld,houghp", params_file, out_file;
  int runs = 3;
  app.add_option("frames", inputs, "images, folders of images, or folders of frame folders (NAME/image.png)")->required();
  app.add_option("--size", size_text,
                 "frame size WxH every frame is resized to (cv::INTER_AREA), or native; the "
                 "paper's is 384x288");
  app.add_option("--runs", runs, "runs over all frames (each run times every entry once)");
  app.add_option("--methods", methods_text, "whole-pipeline methods, comma-separated");
  app.add_option("--lines", lines_text, "line sources of the line-stage table");
  app.add_option("--params", params_file, "JSON options, as for lineseg segment --params");
  app.add_option("--out", out_file, "also write the table as JSON (lineseg.bench/1)");
  CLI11_PARSE(app, argc, argv);
  if (app.count("--out") > 0) CheckOutputFile(out_file);  // before minutes of timing

  const cv::Size size = ParseSize(size_text);
  MethodOptions base;
  if (!params_file.empty()) ApplyMethodOptionsJson(ReadJsonFile(params_file), params_file, &base);

  // Entries first, so that a bad name fails before frames are read.
  std::vector<MethodOptions> method_options, line_options;
  for (const std::string& m : SplitCommas(methods_text)) {
    MethodOptions o = base;
    const MethodOptions named = MethodOptionsFor(m);
    o.method = named.method;
    o.lines = named.lines;
    std::string error;
    if (!o.Check(&error)) throw Error("--methods: " + error);
    method_options.push_back(o);
  }
  for (const std::string& l : SplitCommas(lines_text)) {
    MethodOptions o = base;
    o.method = "paper";
    o.lines = l;
    o.lines_only = true;
    std::string error;
    if (!o.Check(&error)) throw Error("--lines: " + error);
    line_options.push_back(o);
  }

  std::vector<BenchFrame> frames;
  for (const fs::path& p : FramePaths(inputs)) {
    cv::Mat bgr = ToBgr8(ReadImage(p));
    if (!size.empty() && bgr.size() != size) cv::resize(bgr, bgr, size, 0, 0, cv::INTER_AREA);
    const bool frame_folder = p.filename() == "image.png" && p.has_parent_path();
    frames.push_back({frame_folder ? p.parent_path().filename().string() : p.filename().string(),
                      bgr});
  }
  // The line table starts from the preprocessed grey frame, computed once per frame.
  std::vector<cv::Mat> greys;
  for (const BenchFrame& f : frames) greys.push_back(Preprocess(f.bgr, base.paper.lines.preprocess).grey);
  const auto grey_of = [&frames, &greys](const BenchFrame& f) -> const cv::Mat& {
    return greys[&f - frames.data()];
  };

  cv::setNumThreads(1);
  std::vector<BenchEntry> entries;
  for (const MethodOptions& o : method_options) {
    entries.push_back({"method", o.OutputName(), [o](const BenchFrame& f) {
                         const auto t = Clock::now();
                         const Segmentation s = SegmentImageWithMethod(f.bgr, o);
                         return FromSegmentation(s, MsSince(t));
                       }});
  }
  for (const MethodOptions& o : line_options) {
    entries.push_back({"lines", o.lines, [o, grey_of](const BenchFrame& f) {
                         const auto t = Clock::now();
                         const TimedLines l = DetectLinesWithSource(grey_of(f), o);
                         TimedRun run{MsSince(t), {{"edges", l.ms_edges}, {"lines", l.ms_lines}},
                                      static_cast<int>(l.segments.size())};
                         return run;
                       }});
  }
  const EdgeOptions edge_options = base.paper.lines.edges;
  entries.push_back({"lines", "canny", [edge_options, grey_of](const BenchFrame& f) {
                       const auto t = Clock::now();
                       const cv::Mat edges = DetectEdges(grey_of(f), edge_options);
                       return TimedRun{MsSince(t), {}, cv::countNonZero(edges)};
                     }});

  std::printf("lineseg bench: %zu frames from %s, 1 thread (cv::setNumThreads(1))\n",
              frames.size(), inputs.size() == 1 ? inputs[0].c_str() : "several inputs");
  const SpeedComparison c = CompareSpeed(frames, entries, runs);
  std::printf("%s", FormatSpeedTable(c, "paper").c_str());
  std::printf("(count: regions for methods, segments for line sources, edge pixels for canny)\n");

  std::printf("%s", FormatSpeedRatios(c, {{"method", "paper", "issa"},
                                            {"lines", "paper", "edlines"},
                                            {"lines", "paper", "issa"}})
                        .c_str());
  if (!out_file.empty()) {
    Json j = ToJson(c);
    j["inputs"] = inputs;
    j["params"] = MethodOptionsToJson(base);
    WriteJsonFile(out_file, j);
    std::printf("wrote %s\n", out_file.c_str());
  }
  return 0;
}

}  // namespace lineseg::cli
