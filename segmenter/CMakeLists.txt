# segmenter: see ARCHITECTURE.md and segmenter/README.md.

# Stages 1-5: the paper's line detector.
lineseg_add_library(segmenter_preprocess SOURCES preprocess/preprocess.cc DEPS lineseg_core)
lineseg_add_library(segmenter_edges SOURCES edges/edges.cc DEPS lineseg_core)
lineseg_add_library(segmenter_thinning SOURCES thinning/thinning.cc DEPS lineseg_core)
lineseg_add_library(segmenter_chains SOURCES chains/chains.cc DEPS lineseg_core)
lineseg_add_library(segmenter_lines
  SOURCES lines/lines.cc lines/paper_lines.cc
  DEPS lineseg_segmenter_preprocess lineseg_segmenter_edges lineseg_segmenter_thinning
       lineseg_segmenter_chains)

lineseg_add_test(segmenter preprocess SOURCES preprocess/preprocess_test.cc
  DEPS lineseg_segmenter_preprocess)
lineseg_add_test(segmenter edges SOURCES edges/edges_test.cc DEPS lineseg_segmenter_edges)
lineseg_add_test(segmenter thinning SOURCES thinning/thinning_test.cc
  DEPS lineseg_segmenter_thinning)
lineseg_add_test(segmenter chains SOURCES chains/chains_test.cc DEPS lineseg_segmenter_chains)
lineseg_add_test(segmenter lines SOURCES lines/lines_test.cc lines/paper_lines_test.cc
  DEPS lineseg_segmenter_lines)
lineseg_add_test(segmenter lines_york SOURCES lines/paper_lines_york_test.cc
  DEPS lineseg_segmenter_lines LABELS accuracy TIMEOUT 300)

# Stages 6-10 (arrangement, polygons, homogeneity, merge, objects).
lineseg_add_library(segmenter_arrangement
  SOURCES arrangement/arrangement.cc polygons/polygons.cc
  DEPS lineseg_core)
lineseg_add_library(segmenter_polygon_stages
  SOURCES evidence/evidence.cc homogeneity/homogeneity.cc merge/merge.cc objects/objects.cc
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
lineseg_add_test(segmenter merge
  SOURCES merge/merge_test.cc DEPS lineseg_segmenter_polygon_stages)

# The whole pipeline (stages 1-10), its options and lineseg.segmentation/1 IO, the panels.
lineseg_add_library(segmenter_pipeline
  SOURCES pipeline/pipeline.cc pipeline/options_io.cc pipeline/presets.cc pipeline/segmentation_io.cc
          pipeline/panels.cc
  DEPS lineseg_segmenter_lines lineseg_segmenter_polygon_stages)
lineseg_add_test(segmenter pipeline
  SOURCES pipeline/pipeline_test.cc DEPS lineseg_segmenter_pipeline)
lineseg_add_test(segmenter pipeline_york SOURCES pipeline/pipeline_york_test.cc
  DEPS lineseg_segmenter_pipeline LABELS accuracy TIMEOUT 300)
lineseg_add_test(segmenter presets SOURCES pipeline/presets_test.cc
  DEPS lineseg_segmenter_pipeline)
lineseg_add_test(segmenter presets_york SOURCES pipeline/presets_york_test.cc
  DEPS lineseg_segmenter_pipeline LABELS accuracy TIMEOUT 300)

# Baselines (issue 4): the ISSA-style line source and the pixel-based region segmenters.
add_subdirectory(issa)
add_subdirectory(regions)
add_subdirectory(baselines)

# Line detectors a user would pick instead (issue 4): lsd, edlines, fld, houghp.
add_subdirectory(linesources)
