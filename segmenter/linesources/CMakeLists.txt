lineseg_add_library(linesources SOURCES line_sources.cc DEPS lineseg_core lineseg_segmenter_lines lineseg_segmenter_issa
  ${OpenCV_LIBS})

lineseg_add_test(segmenter/linesources linesources SOURCES line_sources_test.cc
  DEPS lineseg_linesources)
