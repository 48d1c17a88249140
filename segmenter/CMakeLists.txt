# segmenter: see ARCHITECTURE.md and segmenter/README.md.

# Stages 6-10 (arrangement, polygons, homogeneity, merge, objects).
lineseg_add_library(segmenter_arrangement
  SOURCES arrangement/arrangement.cc polygons/polygons.cc
  DEPS lineseg_core)
lineseg_add_library(segmenter_polygon_stages
  SOURCES homogeneity/homogeneity.cc merge/merge.cc objects/objects.cc
          pipeline/polygon_stages.cc
  DEPS lineseg_segmenter_arrangement)
lineseg_add_test(segmenter arrangement
  SOURCES arrangement/arrangement_test.cc DEPS lineseg_segmenter_arrangement)
lineseg_add_test(segmenter polygons
  SOURCES polygons/polygons_test.cc DEPS lineseg_segmenter_arrangement)
lineseg_add_test(segmenter homogeneity
  SOURCES homogeneity/homogeneity_test.cc DEPS lineseg_segmenter_polygon_stages)
lineseg_add_test(segmenter polygon_stages
  SOURCES pipeline/polygon_stages_test.cc DEPS lineseg_segmenter_polygon_stages)

# Baselines (issue 4): the ISSA-style line source and the pixel-based region segmenters.
add_subdirectory(issa)
add_subdirectory(regions)
add_subdirectory(baselines)
