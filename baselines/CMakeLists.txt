# baselines: what the paper's method is compared with, one layer above segmenter/ (see
# ARCHITECTURE.md and baselines/README.md). One folder and one library each.

# ISSA (the paper's predecessor): orientation-selective Hough lines, and the ISSA method =
# those lines through the paper's stages 6-10.
lineseg_add_library(baselines_issa SOURCES issa/issa_lines.cc issa/issa_method.cc
  DEPS lineseg_segmenter_edges lineseg_segmenter_pipeline ${OpenCV_LIBS})
lineseg_add_test(baselines/issa SOURCES issa/issa_lines_test.cc issa/issa_method_test.cc
  DEPS lineseg_baselines_issa)

# Line detectors a user would pick instead: LSD, EDLines, FLD, HoughP (OpenCV).
lineseg_add_library(baselines_line_sources SOURCES line_sources/line_sources.cc
  DEPS lineseg_core lineseg_segmenter_lines lineseg_baselines_issa ${OpenCV_LIBS})
lineseg_add_test(baselines/line_sources SOURCES line_sources/line_sources_test.cc
  DEPS lineseg_baselines_line_sources)

# Pixel-based region segmenters: Felzenszwalb-Huttenlocher, mean shift, and the
# label-image-to-regions step they share.
lineseg_add_library(baselines_pixel_segmenters
  SOURCES pixel_segmenters/label_regions.cc pixel_segmenters/felzenszwalb.cc
          pixel_segmenters/meanshift.cc pixel_segmenters/pixel_methods.cc
  DEPS lineseg_core ${OpenCV_LIBS})
lineseg_add_test(baselines/pixel_segmenters
  SOURCES pixel_segmenters/label_regions_test.cc pixel_segmenters/pixel_segmenters_test.cc
  DEPS lineseg_baselines_pixel_segmenters)

# The method registry: every method and line source by name, behind one call.
lineseg_add_library(baselines_registry
  SOURCES registry/baseline_params.cc registry/registry.cc
  DEPS lineseg_baselines_issa lineseg_baselines_line_sources lineseg_baselines_pixel_segmenters
       lineseg_segmenter_pipeline)
lineseg_add_test(baselines/registry
  SOURCES registry/baseline_params_test.cc registry/registry_test.cc
  DEPS lineseg_baselines_registry)

# The baselines on a rendered corridor (needs OSMesa).
lineseg_add_test(baselines SUFFIX render SOURCES baselines_render_test.cc
  DEPS lineseg_baselines_registry lineseg_scenegen_testing LABELS render)
