# Options of the baselines as JSON (params block, --params).
lineseg_add_library(segmenter_baselines
  SOURCES baseline_params.cc region_methods.cc issa_method.cc methods.cc
  DEPS lineseg_core lineseg_segmenter_issa lineseg_segmenter_regions
       lineseg_segmenter_polygon_stages lineseg_segmenter_pipeline lineseg_linesources)
lineseg_add_test(segmenter/baselines baseline_params SOURCES baseline_params_test.cc
  DEPS lineseg_segmenter_baselines)
lineseg_add_test(segmenter/baselines issa_method SOURCES issa_method_test.cc
  DEPS lineseg_segmenter_baselines)
lineseg_add_test(segmenter/baselines methods SOURCES methods_test.cc
  DEPS lineseg_segmenter_baselines)
