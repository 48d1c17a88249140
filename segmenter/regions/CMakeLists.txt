# Pixel-based region segmenters (the baselines a user would pick instead of the paper's
# method) and the label-image-to-regions helper they share.
lineseg_add_library(segmenter_regions
  SOURCES label_regions.cc felzenszwalb.cc meanshift.cc
  DEPS lineseg_core ${OpenCV_LIBS})
lineseg_add_test(segmenter/regions label_regions SOURCES label_regions_test.cc
  DEPS lineseg_segmenter_regions)
lineseg_add_test(segmenter/regions region_methods SOURCES region_methods_test.cc
  DEPS lineseg_segmenter_regions)
