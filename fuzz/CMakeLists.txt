# libFuzzer targets (fuzz/README.md): clang's -fsanitize=fuzzer on top of the ASan + UBSan of
# LINESEG_SANITIZE. Built by the asan preset (with a ctest smoke run each, label `fuzz`)
# and the fuzz preset (optimised, for long runs).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "LINESEG_FUZZ needs clang (the asan and fuzz presets select it)")
endif()

# Executions of each smoke test: enough to run the seed corpus and the committed regression
# inputs, then mutate for a few seconds (fixed -seed, so a run is reproducible).
set(LINESEG_FUZZ_SMOKE_RUNS 2000 CACHE STRING "executions per fuzz target in the ctest smoke")

# lineseg_add_fuzzer(<name> SOURCES ... DEPS ... [SEEDS dir...] [DICT file] [MAX_LEN n]
#                    [SMOKE_RUNS n])
#   fuzz_<name>; corpus folders: fuzz/corpus/<name> (committed seeds), fuzz/regressions/<name>
#   (inputs that once failed), plus SEEDS (e.g. scenes/). The smoke test writes new inputs
#   to build/fuzz_corpus/<name> only.
function(lineseg_add_fuzzer name)
  cmake_parse_arguments(ARG "" "DICT;MAX_LEN;SMOKE_RUNS" "SOURCES;DEPS;SEEDS" ${ARGN})
  if(NOT ARG_SMOKE_RUNS)
    set(ARG_SMOKE_RUNS ${LINESEG_FUZZ_SMOKE_RUNS})
  endif()
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPS})
  set(dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND dirs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  list(APPEND dirs ${ARG_SEEDS})
  set(flags -seed=1 -runs=${ARG_SMOKE_RUNS} -timeout=60 -rss_limit_mb=4096)
  if(ARG_DICT)
    list(APPEND flags -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${ARG_DICT})
  endif()
  if(ARG_MAX_LEN)
    list(APPEND flags -max_len=${ARG_MAX_LEN})
  endif()
  set(work ${PROJECT_BINARY_DIR}/fuzz_corpus/${name})
  # The same flags for the long runs of fuzz/README.md.
  set_target_properties(fuzz_${name} PROPERTIES LINESEG_FUZZ_FLAGS "${flags}")
  if(LINESEG_BUILD_TESTS)
    add_test(NAME fuzz/${name}_smoke
             COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                     sh -c "mkdir -p '${work}' && exec \"$0\" \"$@\""
                     $<TARGET_FILE:fuzz_${name}> ${flags} ${work} ${dirs})
    set_tests_properties(fuzz/${name}_smoke PROPERTIES LABELS fuzz TIMEOUT 900)
  endif()
  file(WRITE ${PROJECT_BINARY_DIR}/fuzz_flags/${name}.txt "${flags};${dirs}")
endfunction()

lineseg_add_fuzzer(scene SOURCES scene_fuzzer.cc
                   DEPS lineseg_scenegen_groundtruth lineseg_scenegen_scene SEEDS ${PROJECT_SOURCE_DIR}/scenes DICT scene.dict MAX_LEN 8192)
lineseg_add_fuzzer(segmentation_json SOURCES segmentation_json_fuzzer.cc
                   DEPS lineseg_segmenter_pipeline DICT json.dict MAX_LEN 8192)
lineseg_add_fuzzer(gt_json SOURCES gt_json_fuzzer.cc DEPS lineseg_scenegen_groundtruth
                   DICT json.dict MAX_LEN 8192)
lineseg_add_fuzzer(golden_json SOURCES golden_json_fuzzer.cc DEPS lineseg_eval_golden
                   SEEDS ${PROJECT_SOURCE_DIR}/golden/default DICT json.dict MAX_LEN 16384)
lineseg_add_fuzzer(params_json SOURCES params_json_fuzzer.cc DEPS lineseg_baselines_registry
                   DICT options.dict MAX_LEN 4096)
lineseg_add_fuzzer(options SOURCES options_fuzzer.cc
                   DEPS lineseg_baselines_registry lineseg_scenegen_scene
                   DICT options.dict MAX_LEN 1024)
lineseg_add_fuzzer(segmenter SOURCES segmenter_fuzzer.cc DEPS lineseg_baselines_registry
                   MAX_LEN 4096)
lineseg_add_fuzzer(arrangement SOURCES arrangement_fuzzer.cc
                   DEPS lineseg_segmenter_polygons lineseg_segmenter_arrangement MAX_LEN 800
                   SMOKE_RUNS 300)  # ~10 executions a second under ASan: 2000 took 210 s
