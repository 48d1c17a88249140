# The evaluation harness: suite frames (render once or reuse), methods, scores, results files.
lineseg_add_library(eval_suite SOURCES frames.cc methods.cc suite_eval.cc
  DEPS lineseg_eval_metrics lineseg_eval_oracle lineseg_scenegen_scene
       lineseg_scenegen_groundtruth lineseg_render lineseg_segmenter_baselines lineseg_linesources lineseg_core)

lineseg_add_test(eval/suite suite SOURCES suite_test.cc DEPS lineseg_eval_suite LABELS render)
lineseg_add_test(eval/suite sweeps SOURCES sweeps_test.cc DEPS lineseg_eval_suite LABELS unit)
