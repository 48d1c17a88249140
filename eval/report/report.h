// `lineseg report` (cli/report_command.cc parses its flags into ReportOptions): the illumination sweeps of issue 6 through the suite evaluation, the
// Fig. 6 panels of one scene, then reports/make_report.py -> DIR/index.html.
//   lineseg report --out DIR [--suite scenes/] [--random N --seed S]
//                  [--methods lineseg,paper,issa,felzenszwalb,meanshift] [--quick]
//                  [--sweep-scenes K] [--gallery N] [--quiet]
//                  [--jobs N] [--resume] [--keep-frames]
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
//   frames/         the frames the page shows (gallery, panels), or all with --keep-frames
//   eval/           run.json, records.jsonl, results.json, results.csv (lineseg.results/3),
//                   segmentations/ of the gallery frames
//   panels/         the Fig. 6 panels of the first plain frame (paper's method)
//   plots/, index.html   written by reports/make_report.py

#include <filesystem>
#include <string>
#include <vector>

#include "eval/suite/method_params.h"

namespace lineseg::eval {

struct ReportOptions {
  std::filesystem::path out_dir;             // DIR
  // The suite: scenes_dir and/or random_count corridors of random_seed; with neither,
  // default_scenes_dir (the source tree's scenes/).
  std::filesystem::path scenes_dir, default_scenes_dir;
  int random_count = 0;
  uint64_t seed = 1;
  std::vector<std::string> methods = {"lineseg", "paper", "issa", "felzenszwalb", "meanshift"};
  MethodParams params;                       // --params, --set (cli/option_grammar.h)
  std::vector<std::string> scene_overrides;  // --scene-set key=value, every frame
  // A York Urban style folder (NAME.jpg + NAME.lines): the real-photograph section (line
  // table and a gallery of york_gallery segmented photographs); empty: the section says it
  // was not run.
  std::filesystem::path york_dir;
  // lineseg.growth/1 of `lineseg bench --growth --out FILE`: the partition growth plot of the
  // speed section (empty: none).
  std::filesystem::path growth_file;
  int york_gallery = 4;
  int sweep_scenes = -1;  // K: each axis sweeps the first K scenes it changes; -1: all
  int gallery = 4;        // worst frames per method in the gallery, 0..12
  bool quick = false;     // the small run described above
  bool quiet = false;     // no progress and notes on stderr, no summary table
  // Issue 15: frames evaluated in parallel, --resume of eval/records.jsonl, and frames/
  // holding every frame (default: only the frames the page shows, rendered again after
  // the evaluation: the gallery's and the first one).
  int jobs = 1;
  bool resume = false, keep_frames = false;
  // The plotting step: an interpreter with matplotlib, numpy and jinja2, and
  // reports/make_report.py.
  std::string python;
  std::filesystem::path report_script;

  bool Check(std::string* error) const;
};

// Renders, evaluates, draws the panels and runs the plotting script. Returns 0 and sets
// *index_html, or the script's non-zero exit code (2 bad input, 3 interpreter without
// matplotlib; the message is on stderr, the results stay in DIR/eval). Throws Error on bad
// options, scenes or methods.
int MakeReport(const ReportOptions& options, std::filesystem::path* index_html);

}  // namespace lineseg::eval
