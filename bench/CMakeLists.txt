# bench: see ARCHITECTURE.md

# Every program may use all of core/ (image files, polygon booleans, OpenCV as core links it),
# also where the library it measures links only lineseg_core_base (the segmenter).
link_libraries(lineseg_core)

# Baselines (issue 4): the ISSA line source and the pixel-based region segmenters.
add_executable(baselines_bench baselines_bench.cc)
target_link_libraries(baselines_bench PRIVATE lineseg_baselines_issa lineseg_baselines_pixel_segmenters
  benchmark::benchmark)
target_compile_definitions(baselines_bench PRIVATE LINESEG_YORK_DIR="${LINESEG_YORK_DIR}")

# The OSMesa renderer (issue 2): frames per second of Renderer::Render at 384x288.
add_executable(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE lineseg_scenegen_testing benchmark::benchmark)

# Line detection (issue 3, stages 1-5): the paper's detector vs EDLines, LSD, FLD, Canny.
add_executable(lines_bench lines_bench.cc)
target_link_libraries(lines_bench PRIVATE lineseg_segmenter_lines benchmark::benchmark)
target_compile_definitions(lines_bench PRIVATE LINESEG_YORK_DIR="${LINESEG_YORK_DIR}")

# scenegen (issue 2): render + analytic ground truth over the default suite, and the ground
# truth alone, at 384x288 in one GL context.
add_executable(scenegen_bench scenegen_bench.cc)
target_link_libraries(scenegen_bench PRIVATE lineseg_scenegen_views benchmark::benchmark)
target_compile_definitions(scenegen_bench PRIVATE LINESEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Render + ground truth over random corridors, split into its parts (issue 15).
add_executable(render_parts_bench render_parts_bench.cc)
target_link_libraries(render_parts_bench PRIVATE lineseg_scenegen_views benchmark::benchmark)

# The paper's pipeline (issue 3): per-stage times at 384x288 with cv::Canny as the reference.
add_executable(segment_bench segment_bench.cc)
target_link_libraries(segment_bench PRIVATE lineseg_segmenter_pipeline benchmark::benchmark)
target_compile_definitions(segment_bench PRIVATE LINESEG_YORK_DIR="${LINESEG_YORK_DIR}")

# Stage 6 growth (issue 13): full arrangement vs kinetic partition, 10..2000 random segments.
add_executable(partition_bench partition_bench.cc)
target_link_libraries(partition_bench PRIVATE lineseg_eval_speed benchmark::benchmark)
# The Manhattan-frame stage (issue 12) alone on the York photos' paper lines.
add_executable(manhattan_bench manhattan_bench.cc)
target_link_libraries(manhattan_bench PRIVATE lineseg_segmenter_lines lineseg_segmenter_manhattan
  benchmark::benchmark)
target_compile_definitions(manhattan_bench PRIVATE LINESEG_YORK_DIR="${LINESEG_YORK_DIR}")

# SegmentImage on one photo (cv::imread, no OpenImageIO), for valgrind --tool=callgrind.
add_executable(segment_once segment_once.cc)
target_link_libraries(segment_once PRIVATE lineseg_segmenter_pipeline)
