lineseg_add_library(eval_metrics
  SOURCES assignment.cc line_metrics.cc region_metrics.cc semantic_metrics.cc timing.cc
  DEPS lineseg_core)

lineseg_add_test(eval/metrics
  SOURCES assignment_test.cc line_metrics_test.cc region_metrics_test.cc semantic_metrics_test.cc timing_test.cc
  DEPS lineseg_eval_metrics)
