# The ISSA-style line source (orientation-selective Hough); see issa_lines.h.
lineseg_add_library(segmenter_issa SOURCES issa_lines.cc DEPS lineseg_core lineseg_segmenter_edges ${OpenCV_LIBS})
lineseg_add_test(segmenter/issa issa_lines SOURCES issa_lines_test.cc DEPS lineseg_segmenter_issa)
