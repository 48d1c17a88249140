#pragma once
// One rendered view with its ground truth, and its files: what `lineseg render` does per
// scene, as a library so that tests and benchmarks run exactly the same code.
//
//   DIR/<scene>/image.png   CV_8UC3, what the camera delivers (render/ camera effects)
//   DIR/<scene>/ids.png     16-bit instance ids rendered by GL, 0 = nothing
//   DIR/<scene>/gt.json     lineseg.gt/1 (groundtruth/gt_io.h)
//   DIR/<scene>/scene.json  the scene with every default filled in (re-renders the view)

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenegen/groundtruth/gt_io.h"
#include "scenegen/render/renderer.h"
#include "scenegen/scene/scene.h"

namespace lineseg::scenegen {

struct LoadedScene {
  Scene scene;
  nlohmann::json json;  // normalized: every field present
};

// Reads a scene file (the scene is named after the file's stem), applies the "key=value"
// overrides in order and checks the result. Throws Error naming the file and field.
LoadedScene LoadSceneFile(const std::filesystem::path& path,
                          const std::vector<std::string>& overrides);
// RandomSceneJson(seed, index) with the overrides applied.
LoadedScene LoadRandomScene(uint64_t seed, int index, const std::vector<std::string>& overrides);

struct SceneView {
  RenderedView rendered;
  GroundTruth gt;
};

// Builds the world, renders it and computes the analytic ground truth.
SceneView RenderSceneView(Renderer& renderer, const Scene& scene);

// Writes the four files into `dir` (created), each atomically.
void WriteSceneView(const std::filesystem::path& dir, const SceneView& view,
                    const nlohmann::json& scene_json);

// What RenderScenesToFolder did.
struct RenderRunStats {
  int workers = 1;
  double wall_s = 0;     // the whole call, files included
  double compute_s = 0;  // RenderSceneView summed over the views (per-view wall times)
  std::string gl_renderer;
};

// Renders every scene into out_dir/<scene name>/ (WriteSceneView) on `jobs` worker threads
// (0: one per core; never more than the scenes), each with its own Renderer made in its own
// thread (PreferOneRasterThreadPerContext for more than one), each taking the next scene
// when done with one; the files do not depend on `jobs`
// (each view is rendered by one context, and llvmpipe is deterministic). `progress(done)`
// is called after each scene, under a lock. The first error stops the workers and is
// rethrown.
RenderRunStats RenderScenesToFolder(const std::vector<LoadedScene>& scenes,
                                    const std::filesystem::path& out_dir, int jobs,
                                    const std::function<void(size_t)>& progress = {});

}  // namespace lineseg::scenegen
