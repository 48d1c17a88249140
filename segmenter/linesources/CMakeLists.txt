lineseg_add_library(linesources SOURCES line_sources.cc DEPS lineseg_core ${OpenCV_LIBS})

lineseg_add_test(segmenter/linesources linesources SOURCES line_sources_test.cc
  DEPS lineseg_linesources)
