# bench: see ARCHITECTURE.md

# Baselines (issue 4): the ISSA line source and the pixel-based region segmenters.
add_executable(baselines_bench baselines_bench.cc)
target_link_libraries(baselines_bench PRIVATE lineseg_segmenter_issa lineseg_segmenter_regions
  benchmark::benchmark)
target_compile_definitions(baselines_bench PRIVATE LINESEG_YORK_DIR="${LINESEG_YORK_DIR}")
