# Speed comparison of methods and line sources over the same frames (lineseg bench).
lineseg_add_library(eval_speed SOURCES speed_comparison.cc partition_growth.cc
  DEPS lineseg_core lineseg_eval_metrics lineseg_segmenter_polygons)
lineseg_add_test(eval/speed SOURCES speed_comparison_test.cc partition_growth_test.cc
  DEPS lineseg_eval_speed)
