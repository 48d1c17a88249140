// lineseg report: flags -> eval::ReportOptions -> eval::MakeReport (eval/report/report.h,
// which documents the frames and the layout of DIR).
//   lineseg report --out DIR [--suite scenes/] [--random N --seed S]
//                  [--methods lineseg,paper,issa,felzenszwalb,meanshift] [--quick]
//                  [--sweep-scenes K] [--gallery N] [--quiet] [--jobs N] [--resume]
//                  [--keep-frames] [--york DIR [--york-gallery N]] [--growth FILE]
//                  [--params FILE] [--set [method:]section.option=value]...
//                  [--scene-set key=value]...   (method options: cli/option_grammar.h)
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/commands.h"
#include "cli/data_dir.h"
#include "cli/flags.h"
#include "cli/option_grammar.h"
#include "eval/report/report.h"

namespace lineseg::cli {

int RunReport(int argc, char** argv) {
  CLI::App app{
      "Illumination sweeps of every method on the same frames, the Fig. 6 panels of one "
      "scene, plots and one HTML page (DIR/index.html)."};
  app.name("lineseg report");
  eval::ReportOptions args;
  std::string out_dir, scenes_dir, methods = "lineseg,paper,issa,felzenszwalb,meanshift";
  app.add_option("--out", out_dir, "report folder (frames/, eval/, panels/, plots/, index.html)")
      ->required();
  app.add_option("--suite", scenes_dir, "folder of scene JSON files (default: the source tree's scenes/ unless --random)");
  app.add_option("--random", args.random_count, "also N procedural corridors");
  AddSeedOption(&app, &args.seed, "seed of the procedural corridors");
  app.add_option("--methods", methods,
                 "comma-separated: paper, issa, felzenszwalb, meanshift, lines:<source>")
      ->capture_default_str();
  app.add_option("--sweep-scenes", args.sweep_scenes,
                 "sweep each lighting axis over the first K scenes it changes (default: all)");
  app.add_flag("--quick", args.quick,
               "small run for tests: the first 2 plain frames, 3 values per sweep axis");
  app.add_option("--gallery", args.gallery, "worst frames per method in the gallery (0..12)")
      ->capture_default_str();
  app.add_flag("--quiet", args.quiet, "print only the path of index.html");
  app.add_option("--jobs", args.jobs, "frames evaluated in parallel (one GL context each)")
      ->capture_default_str();
  app.add_flag("--resume", args.resume,
               "keep DIR/eval/records.jsonl of an earlier run of the same report and "
               "evaluate only what it lacks");
  app.add_flag("--keep-frames", args.keep_frames,
               "store every frame in DIR/frames (default: only the frames the page shows)");
  MethodOptionFlags option_flags;
  AddMethodOptionFlags(&app, &option_flags);
  app.add_option("--scene-set", args.scene_overrides,
                 "scene override key=value for every frame (the keys of lineseg render --set)");
  app.add_option("--york", args.york_dir,
                 "York Urban style folder (NAME.jpg + NAME.lines): add the real-photograph "
                 "section, its line table and a gallery of segmented photographs");
  app.add_option("--growth", args.growth_file,
                 "lineseg.growth/1 file of `lineseg bench --growth --out FILE`: adds the plot "
                 "of partition time against the number of segments");
  app.add_option("--york-gallery", args.york_gallery,
                 "photographs in the real-photograph gallery (1..12)")
      ->capture_default_str()
      ->check(CLI::Range(1, 12));
  CLI11_PARSE(app, argc, argv);
  args.out_dir = out_dir;
  args.scenes_dir = scenes_dir;
  const std::filesystem::path data_dir = DataDir();
  args.default_scenes_dir = data_dir / "scenes";
  args.methods = SplitCommas(methods);
  args.params = ToMethodParams(option_flags, args.methods, "report");
  // The interpreter the presets pin (/usr/bin/python3, with matplotlib) and the data folder
  // holding reports/make_report.py (cli/data_dir.h).
  args.python = LINESEG_PYTHON;
  args.report_script = data_dir / "reports" / "make_report.py";
  std::filesystem::path index_html;
  const int code = eval::MakeReport(args, &index_html);
  if (code == 0) std::printf("%s\n", index_html.c_str());
  return code;
}

}  // namespace lineseg::cli
