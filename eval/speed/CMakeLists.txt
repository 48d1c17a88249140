# Speed comparison of methods and line sources over the same frames (lineseg bench).
lineseg_add_library(eval_speed SOURCES speed_comparison.cc DEPS lineseg_core lineseg_eval_metrics)
lineseg_add_test(eval/speed SOURCES speed_comparison_test.cc DEPS lineseg_eval_speed)
