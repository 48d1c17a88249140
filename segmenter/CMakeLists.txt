# segmenter: exactly the paper's ten stages, one folder and one library per stage, and the
# pipeline that chains them. See ARCHITECTURE.md and segmenter/README.md.

# Stages 1-5: the paper's line detector.
lineseg_add_library(segmenter_preprocess SOURCES preprocess/preprocess.cc DEPS lineseg_core_base)
lineseg_add_library(segmenter_edges SOURCES edges/edges.cc DEPS lineseg_core_base)
lineseg_add_library(segmenter_thinning SOURCES thinning/thinning.cc DEPS lineseg_core_base)
lineseg_add_library(segmenter_chains SOURCES chains/chains.cc DEPS lineseg_core_base)
lineseg_add_library(segmenter_lines
  SOURCES lines/lines.cc lines/paper_lines.cc
  DEPS lineseg_segmenter_preprocess lineseg_segmenter_edges lineseg_segmenter_thinning
       lineseg_segmenter_chains)

lineseg_add_test(segmenter/preprocess SOURCES preprocess/preprocess_test.cc
  DEPS lineseg_segmenter_preprocess)
lineseg_add_test(segmenter/edges SOURCES edges/edges_test.cc DEPS lineseg_segmenter_edges)
lineseg_add_test(segmenter/thinning SOURCES thinning/thinning_test.cc
  DEPS lineseg_segmenter_thinning)
lineseg_add_test(segmenter/chains SOURCES chains/chains_test.cc DEPS lineseg_segmenter_chains)
lineseg_add_test(segmenter/lines SOURCES lines/lines_test.cc lines/paper_lines_test.cc
  DEPS lineseg_segmenter_lines)
if(LINESEG_BUILD_EVAL)
  lineseg_add_test(segmenter/lines SUFFIX york SOURCES lines/paper_lines_york_test.cc
    DEPS lineseg_segmenter_lines lineseg_eval_datasets lineseg_eval_metrics LABELS accuracy TIMEOUT 300)
endif()

# After the lines: the Manhattan frame (three orthogonal vanishing directions).
lineseg_add_library(segmenter_manhattan SOURCES manhattan/manhattan.cc DEPS lineseg_core_base)
lineseg_add_test(segmenter/manhattan SOURCES manhattan/manhattan_test.cc
  DEPS lineseg_segmenter_manhattan)
# A class for every region from the Manhattan frame (rules on the outlines).
lineseg_add_library(segmenter_semantics SOURCES semantics/semantics.cc
  DEPS lineseg_segmenter_manhattan)
lineseg_add_test(segmenter/semantics SOURCES semantics/semantics_test.cc
  DEPS lineseg_segmenter_semantics)

# Stages 6-10: arrangement (with its validator), convex faces, homogeneity, merge, objects.
lineseg_add_library(segmenter_arrangement
  SOURCES arrangement/arrangement.cc arrangement/kinetic.cc arrangement/snap_round.cc
          arrangement/validate.cc
  DEPS lineseg_core_base)
lineseg_add_library(segmenter_polygons SOURCES polygons/polygons.cc
  DEPS lineseg_segmenter_arrangement)
lineseg_add_library(segmenter_homogeneity SOURCES homogeneity/homogeneity.cc
  DEPS lineseg_segmenter_polygons)
lineseg_add_library(segmenter_evidence SOURCES evidence/evidence.cc
  DEPS lineseg_segmenter_arrangement)
lineseg_add_library(segmenter_merge SOURCES merge/merge.cc
  DEPS lineseg_segmenter_homogeneity lineseg_segmenter_evidence)
lineseg_add_library(segmenter_objects SOURCES objects/objects.cc DEPS lineseg_segmenter_merge)

lineseg_add_test(segmenter/arrangement
  SOURCES arrangement/arrangement_test.cc arrangement/arrangement_steps_test.cc
          arrangement/validate_test.cc arrangement/kinetic_test.cc
          arrangement/snap_round_test.cc arrangement/findings_test.cc
  DEPS lineseg_segmenter_polygons)
# The planarity property test (issue 16): random and degenerate line sets, every partition.
lineseg_add_test(segmenter/arrangement SUFFIX planarity
  SOURCES arrangement/planarity_property_test.cc DEPS lineseg_segmenter_polygons TIMEOUT 600)
# CGAL (exact predicates and constructions) as the oracle of face counts; tests only.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  lineseg_add_test(segmenter/arrangement SUFFIX cgal
    SOURCES arrangement/cgal_oracle_test.cc DEPS lineseg_segmenter_polygons CGAL::CGAL
    TIMEOUT 600)
  if(LINESEG_SANITIZE AND TARGET test_segmenter_arrangement_cgal)
    # CGAL 5.5's arrangement iterators static_cast a list node to its derived face type
    # (Arrangement_2_iterators.h:293), which UBSan's vptr check reports as a downcast of an
    # object of another type; it is CGAL's header code, not ours, and the build aborts on the
    # first report, so that check is off for this one test (our arrangement code keeps it).
    target_compile_options(test_segmenter_arrangement_cgal PRIVATE -fno-sanitize=vptr)
  endif()
else()
  message(STATUS "CGAL not found (libcgal-dev): the arrangement's CGAL oracle test is not built")
endif()
lineseg_add_test(segmenter/polygons SOURCES polygons/polygons_test.cc
  DEPS lineseg_segmenter_polygons)
lineseg_add_test(segmenter/homogeneity SOURCES homogeneity/homogeneity_test.cc
  DEPS lineseg_segmenter_homogeneity)
lineseg_add_test(segmenter/merge SOURCES merge/merge_test.cc DEPS lineseg_segmenter_merge)
lineseg_add_test(segmenter/objects SOURCES objects/objects_test.cc DEPS lineseg_segmenter_objects)

# The whole pipeline (stages 1-10 and 6-10 from any lines), its options and
# lineseg.segmentation/1 IO, the panels.
lineseg_add_library(segmenter_pipeline
  SOURCES pipeline/polygon_stages.cc pipeline/pipeline.cc pipeline/options_io.cc
          pipeline/presets.cc pipeline/segmentation_io.cc pipeline/panels.cc
          pipeline/segmentation_export.cc
  DEPS lineseg_segmenter_lines lineseg_segmenter_objects lineseg_segmenter_manhattan
       lineseg_segmenter_semantics)
lineseg_add_test(segmenter/pipeline
  SOURCES pipeline/pipeline_test.cc pipeline/polygon_stages_test.cc pipeline/presets_test.cc
          pipeline/segmentation_export_test.cc
  DEPS lineseg_segmenter_pipeline)
lineseg_add_test(segmenter/merge SUFFIX evidence SOURCES merge/evidence_merge_test.cc
  DEPS lineseg_segmenter_pipeline)
if(LINESEG_BUILD_EVAL)
  lineseg_add_test(segmenter/pipeline SUFFIX presets_york SOURCES pipeline/presets_york_test.cc
    DEPS lineseg_segmenter_pipeline lineseg_eval_datasets lineseg_eval_metrics LABELS accuracy
    TIMEOUT 300)
endif()
lineseg_add_test(segmenter/pipeline SUFFIX york SOURCES pipeline/pipeline_york_test.cc
  DEPS lineseg_segmenter_pipeline LABELS accuracy TIMEOUT 300)
