# lineseg report's run: suite and sweep frames, the evaluation, the Fig. 6 panels, then the
# plotting script (reports/make_report.py).
lineseg_add_library(eval_report SOURCES report.cc
  DEPS lineseg_eval_suite lineseg_eval_line_eval lineseg_eval_datasets lineseg_baselines_registry
       lineseg_segmenter_pipeline lineseg_scenegen_render lineseg_core)
lineseg_add_test(eval/report SOURCES report_test.cc DEPS lineseg_eval_report)
