# The evaluation harness: suite frames (render once or reuse), methods, scores, results files.
lineseg_add_library(eval_suite SOURCES frames.cc method_params.cc suite_eval.cc records.cc stream_eval.cc
  DEPS lineseg_eval_metrics lineseg_eval_oracle lineseg_scenegen_scene
       lineseg_scenegen_groundtruth lineseg_scenegen_render lineseg_baselines_registry
       lineseg_core Threads::Threads)

lineseg_add_test(eval/suite SOURCES sweeps_test.cc DEPS lineseg_eval_suite LABELS unit)
lineseg_add_test(eval/suite SUFFIX render SOURCES suite_test.cc DEPS lineseg_eval_suite
  LABELS render)
lineseg_add_test(eval/suite SUFFIX stream SOURCES stream_test.cc DEPS lineseg_eval_suite
  LABELS render)
