// lineseg bench FRAMES... [--size WxH|native] [--runs N] [--methods LIST] [--lines LIST]
//               [--params FILE.json] [--set [method:]section.option=value]... [--out FILE.json]
//               (method options: cli/option_grammar.h)
// lineseg bench --growth [--growth-counts LIST] [--growth-hits K] [--size WxH] [--runs N]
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
#include "cli/image_inputs.h"
#include "cli/option_grammar.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/timer.h"
#include "eval/speed/partition_growth.h"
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
  std::vector<fs::path> paths;
  for (const std::string& a : args) {
    if (fs::is_directory(a)) {
      std::vector<fs::path> in_dir, frame_dirs;
      for (const auto& e : fs::directory_iterator(a)) {
        if (e.is_regular_file() && IsImageFileName(e.path())) in_dir.push_back(e.path());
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

// The options of each method and line source named, checked, so that a bad name fails
// before frames are read.
std::vector<MethodOptions> MethodsToTime(const std::vector<std::string>& names,
                                         const eval::MethodParams& params) {
  std::vector<MethodOptions> out;
  for (const std::string& m : names) {
    // The method's own options (its preset: lineseg's differ from paper's), then --params
    // and --set (cli/option_grammar.h).
    MethodOptions o;
    try {
      o = eval::MethodOptionsOf(m, params);
    } catch (const Error& e) {
      throw Error(std::string("--methods: ") + e.what());
    }
    out.push_back(o);
  }
  return out;
}

std::vector<MethodOptions> LineSourcesToTime(const std::string& names, const MethodOptions& base) {
  std::vector<MethodOptions> out;
  for (const std::string& l : SplitCommas(names)) {
    MethodOptions o = base;
    o.method = "paper";
    o.lines = l;
    o.lines_only = true;
    std::string error;
    if (!o.Check(&error)) throw Error("--lines: " + error);
    out.push_back(o);
  }
  return out;
}

// The frames, decoded and resized to `size` (empty: native), named by file or frame folder.
std::vector<BenchFrame> ReadBenchFrames(const std::vector<std::string>& inputs, cv::Size size) {
  std::vector<BenchFrame> frames;
  for (const fs::path& p : FramePaths(inputs)) {
    cv::Mat bgr = ToBgr8(ReadImage(p));
    if (!size.empty() && bgr.size() != size) cv::resize(bgr, bgr, size, 0, 0, cv::INTER_AREA);
    const bool frame_folder = p.filename() == "image.png" && p.has_parent_path();
    frames.push_back({frame_folder ? p.parent_path().filename().string() : p.filename().string(),
                      bgr});
  }
  return frames;
}

// One entry per method (the whole pipeline), per line source (from the preprocessed grey
// frame, computed once per frame into *greys) and cv::Canny as the line table's reference.
std::vector<BenchEntry> BenchEntries(const std::vector<MethodOptions>& methods,
                                     const std::vector<MethodOptions>& line_sources,
                                     const MethodOptions& base,
                                     const std::vector<BenchFrame>& frames,
                                     std::vector<cv::Mat>* greys) {
  greys->clear();
  for (const BenchFrame& f : frames)
    greys->push_back(Preprocess(f.bgr, base.paper.lines.preprocess).grey);
  const auto grey_of = [&frames, greys](const BenchFrame& f) -> const cv::Mat& {
    return (*greys)[&f - frames.data()];
  };
  std::vector<BenchEntry> entries;
  for (const MethodOptions& o : methods) {
    entries.push_back({"method", o.OutputName(), [o](const BenchFrame& f) {
                         const auto t = Clock::now();
                         const Segmentation s = SegmentImageWithMethod(f.bgr, o);
                         return FromSegmentation(s, MsSince(t));
                       }});
  }
  for (const MethodOptions& o : line_sources) {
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
  // OpenCV's own cv::Canny with the same thresholds (the reference of the speed targets;
  // "canny" above is stage 2, our single-pass implementation of the same map).
  entries.push_back({"lines", "cv_canny", [edge_options, grey_of](const BenchFrame& f) {
                       const auto t = Clock::now();
                       cv::Mat edges;
                       cv::Canny(grey_of(f), edges, edge_options.low_threshold,
                                 edge_options.high_threshold, edge_options.aperture_size,
                                 edge_options.l2_gradient);
                       return TimedRun{MsSince(t), {}, cv::countNonZero(edges)};
                     }});
  return entries;
}

// lineseg bench --growth: time of both partitions against the number of random segments,
// with the fitted exponents; --out writes lineseg.growth/1.
void RunGrowth(const std::string& size_text, const std::string& growth_counts, int growth_hits,
               int runs, int growth_max_full, const std::string& out_file) {
  const cv::Size growth_size = size_text == "384x288" || size_text == "native"
                                   ? cv::Size(640, 480)
                                   : ParseSizeFlag(size_text);
  std::vector<int> counts;
  for (const std::string& c : SplitCommas(growth_counts)) {
    char* end = nullptr;
    const long v = std::strtol(c.c_str(), &end, 10);
    if (end == c.c_str() || *end != 0 || v < 1 || v > 1000000) {
      throw Error("--growth-counts: '" + c + "' is not a count in [1, 1000000]");
    }
    counts.push_back(static_cast<int>(v));
  }
  cv::setNumThreads(1);
  const GrowthResult r = MeasurePartitionGrowth(counts, growth_size.width, growth_size.height,
                                                growth_hits, std::max(1, runs),
                                                growth_max_full);
  std::printf("%s", FormatGrowth(r).c_str());
  if (!out_file.empty()) {
    Json points = Json::array();
    for (const GrowthPoint& p : r.points) {
      points.push_back({{"segments", p.segments},
                        {"full_ms", RoundTo(p.full_ms, 4)},
                        {"full_faces", p.full_faces},
                        {"kinetic_ms", RoundTo(p.kinetic_ms, 4)},
                        {"kinetic_faces", p.kinetic_faces}});
    }
    WriteJsonFile(out_file, {{"schema", "lineseg.growth/1"},
                             {"width", r.width},
                             {"height", r.height},
                             {"kinetic_hits", r.kinetic_hits},
                             {"full_exponent", RoundTo(r.full_exponent, 4)},
                             {"kinetic_exponent", RoundTo(r.kinetic_exponent, 4)},
                             {"points", points}});
    std::printf("wrote %s\n", out_file.c_str());
  }
}

}  // namespace

int RunBench(int argc, char** argv) {
  CLI::App app{
      "Compare the speed of the segmentation methods and line sources over the same frames, "
      "single thread, all in one run: medians with interquartile ranges."};
  app.name("lineseg bench");
  std::vector<std::string> inputs;
  bool growth = false;
  std::string growth_counts = "10,20,50,100,200,500,1000,2000";
  int growth_hits = 2, growth_max_full = 1000;
  std::string size_text = "384x288", methods_text = "lineseg,paper,issa,felzenszwalb,meanshift",
              lines_text = "paper,issa,lsd,edlines,fld,houghp", out_file;
  MethodOptionFlags option_flags;
  int runs = 3;
  app.add_option("frames", inputs, "images, folders of images, or folders of frame folders (NAME/image.png)");
  app.add_flag("--growth", growth,
               "instead: time stage 6 + faces of both partitions against the number of random "
               "segments at 640x480 (or --size), with fitted exponents");
  app.add_option("--growth-counts", growth_counts, "--growth: segment counts, comma-separated");
  app.add_option("--growth-hits", growth_hits, "--growth: K of the kinetic partition")
      ->check(CLI::Range(1, kMaxKineticHits));
  app.add_option("--growth-max-full", growth_max_full,
                 "--growth: the full arrangement is timed up to this many segments");
  app.add_option("--size", size_text,
                 "frame size WxH every frame is resized to (cv::INTER_AREA), or native; the "
                 "paper's is 384x288");
  app.add_option("--runs", runs, "runs over all frames (each run times every entry once)");
  app.add_option("--methods", methods_text, "whole-pipeline methods, comma-separated");
  app.add_option("--lines", lines_text, "line sources of the line-stage table");
  AddMethodOptionFlags(&app, &option_flags);
  app.add_option("--out", out_file, "also write the table as JSON (lineseg.bench/1)");
  CLI11_PARSE(app, argc, argv);
  if (app.count("--out") > 0) CheckOutputFile(out_file);  // before minutes of timing

  if (growth) {
    RunGrowth(size_text, growth_counts, growth_hits, runs, growth_max_full, out_file);
    return 0;
  }
  if (inputs.empty()) throw Error("no frames (lineseg bench FRAMES... or --growth)");

  const cv::Size size = ParseSizeFlag(size_text);
  // The line table's options: the paper's with --params and the unprefixed --set (and
  // those prefixed paper:).
  const std::vector<std::string> method_names = SplitCommas(methods_text);
  std::vector<std::string> known = method_names;
  known.push_back("paper");
  const eval::MethodParams params = ToMethodParams(option_flags, known, "bench");
  const MethodOptions base = eval::MethodOptionsOf("paper", params);

  const std::vector<MethodOptions> methods = MethodsToTime(method_names, params);
  const std::vector<MethodOptions> line_sources = LineSourcesToTime(lines_text, base);
  const std::vector<BenchFrame> frames = ReadBenchFrames(inputs, size);
  std::vector<cv::Mat> greys;
  const std::vector<BenchEntry> entries = BenchEntries(methods, line_sources, base, frames, &greys);
  cv::setNumThreads(1);

  std::printf("lineseg bench: %zu frames from %s, 1 thread (cv::setNumThreads(1))\n",
              frames.size(), inputs.size() == 1 ? inputs[0].c_str() : "several inputs");
  const SpeedComparison c = CompareSpeed(frames, entries, runs);
  std::printf("%s", FormatSpeedTable(c, "paper").c_str());
  std::printf(
      "(count: regions for methods, segments for line sources, edge pixels for canny and "
      "cv_canny)\n");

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
