# Line detectors scored on a dataset of NAME.jpg + NAME.lines (lineseg eval lines).
lineseg_add_library(eval_line_eval SOURCES line_eval.cc
  DEPS lineseg_eval_metrics lineseg_eval_datasets lineseg_baselines_registry lineseg_core)

lineseg_add_test(eval/line_eval SOURCES line_eval_test.cc DEPS lineseg_eval_line_eval)
# Runs the four OpenCV detectors over the 51 York images (~10 s); skips without the data.
lineseg_add_test(eval/line_eval SUFFIX york SOURCES line_eval_york_test.cc
  DEPS lineseg_eval_line_eval LABELS accuracy)
