# lineseg/: the public C++ API, <lineseg/lineseg.h> (installed by cmake/LinesegInstall.cmake).
# A thin layer over segmenter/pipeline: the options of the improved method by default,
# options by name and from/to JSON files, the label image.
lineseg_add_library(api SOURCES lineseg.cc DEPS lineseg_segmenter_pipeline)
lineseg_add_test(lineseg SOURCES lineseg_test.cc DEPS lineseg_api)
