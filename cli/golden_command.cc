// lineseg golden: the accuracy goldens of golden/<suite>/<method>.json.
//   lineseg golden check  [--suite default,seeds] [--methods paper,issa] [--frames DIR]
//                         [--golden-dir DIR] [--source-dir DIR] [--params FILE]
//                         [--set [method:]section.option=value]... (cli/option_grammar.h)
//   lineseg golden update [--allow-new] (same options): shows the diff, then rewrites.
#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/data_dir.h"
#include "cli/flags.h"
#include "cli/option_grammar.h"
#include "core/error.h"
#include "eval/golden/golden.h"

namespace lineseg::cli {
namespace {

namespace fs = std::filesystem;

struct GoldenArgs {
  std::string suites = "default,seeds", methods = "lineseg,paper,issa";
  std::string golden_dir, source_dir;  // default: DataDir()/golden and DataDir()
  std::string frames_dir;
  MethodOptionFlags option_flags;  // --params, --set
  bool allow_new = false;
};

// Evaluates every requested method of one suite on the same frames; one Golden per method.
std::vector<eval::Golden> Evaluate(const GoldenArgs& args, const eval::GoldenSuite& suite,
                                   const std::vector<std::string>& methods) {
  eval::EvalOptions options;
  options.methods = methods;
  options.write_segmentations = false;
  options.params = ToMethodParams(args.option_flags, methods, "golden");
  const fs::path frames_dir =
      args.frames_dir.empty() ? fs::temp_directory_path() / "lineseg-golden-frames" / suite.name
                              : fs::path(args.frames_dir);
  const std::vector<eval::FrameSpec> frames =
      eval::SuiteFrames(eval::SuiteSpecOf(suite, args.source_dir));
  cv::setNumThreads(1);
  const eval::SuiteResult result = eval::EvaluateFrames(frames, frames_dir, frames_dir, options);
  std::vector<eval::Golden> out;
  for (const std::string& m : methods) out.push_back(eval::MakeGolden(result, m, suite, options));
  return out;
}

std::vector<std::string> CheckedMethods(const std::string& list) {
  std::vector<std::string> methods = SplitCommas(list);
  for (const std::string& m : methods) {
    bool known = false;
    for (const std::string& g : eval::GoldenMethods()) known |= g == m;
    if (!known) throw Error("no goldens for method '" + m + "' (valid: lineseg, paper, issa)");
  }
  return methods;
}

int RunCheck(const GoldenArgs& args) {
  const std::vector<std::string> methods = CheckedMethods(args.methods);
  bool passed = true;
  for (const std::string& suite_name : SplitCommas(args.suites)) {
    const eval::GoldenSuite& suite = eval::FindGoldenSuite(suite_name);
    // Read every golden first: a bad file is reported before minutes of evaluation.
    std::vector<eval::Golden> goldens;
    for (const std::string& m : methods)
      goldens.push_back(eval::ReadGolden(eval::GoldenPath(args.golden_dir, suite.name, m)));
    const std::vector<eval::Golden> fresh = Evaluate(args, suite, methods);
    for (size_t i = 0; i < methods.size(); ++i) {
      const eval::GoldenCheck check =
          eval::CheckGolden(goldens[i], fresh[i], eval::GoldenTolerance{});
      std::printf("%s", eval::FormatGoldenCheck(goldens[i], check).c_str());
      double ms = 0;
      for (const auto& [scene, t] : fresh[i].ms_total) ms += t;
      std::printf("  (timing, not gated: %.1f ms per frame on average)\n",
                  ms / std::max<size_t>(1, fresh[i].ms_total.size()));
      passed &= check.Passed();
    }
  }
  return passed ? 0 : 1;
}

int RunUpdate(const GoldenArgs& args) {
  const std::vector<std::string> methods = CheckedMethods(args.methods);
  std::vector<std::pair<fs::path, eval::Golden>> to_write;
  std::vector<std::string> refused;
  for (const std::string& suite_name : SplitCommas(args.suites)) {
    const eval::GoldenSuite& suite = eval::FindGoldenSuite(suite_name);
    std::vector<std::optional<eval::Golden>> old;
    for (const std::string& m : methods) {
      const fs::path path = eval::GoldenPath(args.golden_dir, suite.name, m);
      old.push_back(fs::exists(path) ? std::optional(eval::ReadGolden(path, /*read_v1=*/true))
                                     : std::nullopt);
    }
    const std::vector<eval::Golden> fresh = Evaluate(args, suite, methods);
    for (size_t i = 0; i < methods.size(); ++i) {
      const fs::path path = eval::GoldenPath(args.golden_dir, suite.name, methods[i]);
      const eval::Golden* o = old[i] ? &*old[i] : nullptr;
      const std::string diff = eval::DiffGoldens(o, fresh[i]);
      std::printf("%s: %s\n%s", path.c_str(), diff.empty() ? "unchanged" : "changes:", diff.c_str());
      for (const std::string& s : eval::NewScenes(o, fresh[i]))
        refused.push_back(suite.name + "/" + methods[i] + " " + s);
      to_write.emplace_back(path, fresh[i]);
    }
  }
  if (!refused.empty() && !args.allow_new) {
    std::string list;
    for (const std::string& r : refused) list += "\n  " + r;
    throw Error("refusing to add scenes the goldens have not seen (pass --allow-new):" + list +
                "\nnothing written");
  }
  eval::WriteGoldensAtomically(to_write);
  std::printf("wrote %zu golden file(s)\n", to_write.size());
  return 0;
}

// Renders (or reuses) the suites' frames only: the ctest fixture that the check tests share.
int RunGoldenRender(const GoldenArgs& args) {
  if (args.frames_dir.empty()) throw Error("golden render: --frames is required");
  for (const std::string& suite_name : SplitCommas(args.suites)) {
    const eval::GoldenSuite& suite = eval::FindGoldenSuite(suite_name);
    eval::FramePreparer preparer(args.frames_dir);
    int reused = 0, total = 0;
    for (const eval::FrameSpec& f : eval::SuiteFrames(eval::SuiteSpecOf(suite, args.source_dir))) {
      reused += preparer.Prepare(f).reused;
      ++total;
    }
    std::printf("%s: %d frames in %s (%d reused)\n", suite.name.c_str(), total,
                args.frames_dir.c_str(), reused);
  }
  return 0;
}

}  // namespace

int RunGolden(int argc, char** argv) {
  CLI::App app{"Accuracy goldens: check a fresh evaluation against golden/, or rewrite them."};
  app.name("lineseg golden");
  app.require_subcommand(1);
  GoldenArgs args;
  for (CLI::App* sub :
       {app.add_subcommand("check", "fail when a metric fell below its golden value"),
        app.add_subcommand("update", "re-evaluate, show the diff, rewrite the goldens"),
        app.add_subcommand("render", "only render (or reuse) the suites' frames into --frames")}) {
    sub->add_option("--suite", args.suites, "comma-separated: default, seeds")
        ->capture_default_str();
    sub->add_option("--methods", args.methods, "comma-separated: paper, issa")
        ->capture_default_str();
    sub->add_option("--golden-dir", args.golden_dir,
                    "folder of <suite>/<method>.json (default: the data folder's golden/, "
                    "in the build tree the source's; cli/data_dir.h)");
    sub->add_option("--source-dir", args.source_dir,
                    "folder holding scenes/ (default: the data folder, cli/data_dir.h)");
    sub->add_option("--frames", args.frames_dir,
                    "render into / reuse frames from this folder (default: the temp folder)");
    AddMethodOptionFlags(sub, &args.option_flags, /*deprecated_param=*/true);
    if (sub->get_name() == "update")
      sub->add_flag("--allow-new", args.allow_new, "accept scenes the goldens have not seen");
  }
  CLI11_PARSE(app, argc, argv);
  if (args.source_dir.empty()) args.source_dir = DataDir().string();
  if (args.golden_dir.empty()) args.golden_dir = (DataDir() / "golden").string();
  if (app.got_subcommand("check")) return RunCheck(args);
  if (app.got_subcommand("render")) return RunGoldenRender(args);
  return RunUpdate(args);
}

}  // namespace lineseg::cli
