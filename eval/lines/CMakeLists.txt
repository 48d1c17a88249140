lineseg_add_library(eval_lines SOURCES line_eval.cc
  DEPS lineseg_eval_metrics lineseg_eval_datasets lineseg_linesources lineseg_segmenter_pipeline
       lineseg_segmenter_baselines lineseg_core)

lineseg_add_test(eval/lines lines SOURCES line_eval_test.cc DEPS lineseg_eval_lines)
# Runs the four OpenCV detectors over the 51 York images (~10 s); skips without the data.
lineseg_add_test(eval/lines york SOURCES line_eval_york_test.cc DEPS lineseg_eval_lines
  LABELS accuracy)
