// Renders a procedural corridor, segments it and scores the result against the exact
// ground truth, with the installed components: consumer_eval SEED (the corridor of
// `lineseg render --random 1 --seed SEED`).
#include <lineseg/eval/eval.h>
#include <lineseg/lineseg.h>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer_eval SEED\n");
    return 2;
  }
  namespace sg = lineseg::scenegen;
  const sg::Scene scene = sg::RandomScene(std::strtoull(argv[1], nullptr, 10), 0);  // scenegen
  sg::Renderer renderer;
  const sg::SceneView view = sg::RenderSceneView(renderer, scene);
  const lineseg::Segmentation s =
      lineseg::SegmentImage(view.rendered.image, lineseg::SegmenterOptions{});  // segmenter
  const lineseg::eval::MethodFrameResult r = lineseg::eval::ScoreSegmentation(  // eval
      view.gt, s, /*has_lines=*/true, lineseg::eval::EvalOptions{});
  const lineseg::ClassScore& all = r.classes.at("all");
  std::printf("%dx%d, %zu regions, %d objects, mean IoU %.3f, line recall %.3f\n",
              view.rendered.image.cols, view.rendered.image.rows, s.regions.size(), all.objects,
              all.mean_iou, r.lines.Recall());
  return 0;
}
