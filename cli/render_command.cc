// lineseg render: scene files and/or random corridors -> image.png, ids.png, gt.json.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "cli/commands.h"
#include "cli/flags.h"
#include "core/error.h"
#include "core/file_io.h"
#include "scenegen/views/views.h"

namespace lineseg::cli {

int RunRender(int argc, char** argv) {
  using namespace lineseg::scenegen;
  CLI::App app{
      "Render corridor scenes with their exact ground truth.\n"
      "Writes OUT/<scene>/image.png, ids.png (16-bit instance ids), gt.json (lineseg.gt/1)\n"
      "and scene.json (the scene with all defaults). Scene fields: scenes/README.md or\n"
      "--list-fields."};
  app.name("lineseg render");
  std::vector<std::string> files, overrides;
  int random_count = 0;
  uint64_t seed = 1;
  std::string out;
  bool list_fields = false, quiet = false;
  int jobs = 0;
  app.add_option("scenes", files, "scene JSON files (scenes/*.json)");
  app.add_option("--random", random_count, "also draw N procedural corridors")
      ->check(CLI::Range(0, 100000));
  AddSeedOption(&app, &seed, "seed of the procedural corridors (same seed, same scenes)");
  app.add_option("--set", overrides,
                 "override a field in every scene, e.g. --set lighting.exposure=0.3 (repeatable)");
  app.add_option("--out", out, "output folder");
  app.add_flag("--list-fields", list_fields, "print every scene field (Markdown table) and exit");
  app.add_flag("--quiet", quiet, "no progress output");
  app.add_option("--jobs", jobs,
                 "scenes rendered in parallel, one GL context each (0: one per core; the "
                 "files do not depend on it)")
      ->check(CLI::Range(0, 64));
  CLI11_PARSE(app, argc, argv);

  if (list_fields) {
    std::fputs(FieldTableMarkdown().c_str(), stdout);
    return 0;
  }
  if (out.empty()) throw Error("--out DIR is required");
  if (files.empty() && random_count == 0) {
    throw Error("no scenes: give SCENE.json files and/or --random N");
  }

  // Load and check everything before writing anything.
  std::vector<LoadedScene> scenes;
  for (const std::string& f : files) scenes.push_back(LoadSceneFile(f, overrides));
  for (int i = 0; i < random_count; ++i) scenes.push_back(LoadRandomScene(seed, i, overrides));
  std::set<std::string> names;
  for (const LoadedScene& s : scenes) {
    if (!names.insert(s.scene.name).second) {
      throw Error("two scenes are named '" + s.scene.name + "' (file names must differ)");
    }
    BuildWorld(s.scene);  // geometry errors surface before any output
  }
  const std::filesystem::path out_dir(out);
  EnsureWritableDirectory(out_dir);

  // Progress only for a person watching: stderr is a terminal and not under CI.
  const bool progress = !quiet && isatty(STDERR_FILENO) && std::getenv("CI") == nullptr;
  const RenderRunStats stats = RenderScenesToFolder(scenes, out_dir, jobs, [&](size_t done) {
    if (!progress) return;
    std::fprintf(stderr, "\r[%zu/%zu]", done, scenes.size());
    std::fflush(stderr);
  });
  if (progress) std::fprintf(stderr, "\n");
  // Render + ground truth: the views' own wall times, over the workers that ran at once.
  std::printf("rendered %zu scene(s) into %s in %.2f s (%.1f frames/s with files, %d worker%s); "
              "render + ground truth %.1f fps (%.1f ms per view in each worker, %dx%d first "
              "view), %s\n",
              scenes.size(), out_dir.string().c_str(), stats.wall_s, scenes.size() / stats.wall_s,
              stats.workers, stats.workers == 1 ? "" : "s",
              stats.workers * scenes.size() / stats.compute_s,
              1000 * stats.compute_s / scenes.size(), scenes[0].scene.camera.width,
              scenes[0].scene.camera.height, stats.gl_renderer.c_str());
  return 0;
}

}  // namespace lineseg::cli
