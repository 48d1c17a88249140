# The Manhattan frame scored on a dataset of NAME.jpg + NAME.lines + NAME.vp (lineseg eval vp).
lineseg_add_library(eval_vp_eval SOURCES vp_eval.cc
  DEPS lineseg_eval_metrics lineseg_eval_datasets lineseg_baselines_registry
       lineseg_segmenter_manhattan lineseg_core)

lineseg_add_test(eval/vp_eval SOURCES vp_eval_test.cc DEPS lineseg_eval_vp_eval)
# All 51 York images (~5 s): the accuracy gate against the diamond-space figures.
lineseg_add_test(eval/vp_eval SUFFIX york SOURCES vp_eval_york_test.cc
  DEPS lineseg_eval_vp_eval LABELS accuracy TIMEOUT 300)
