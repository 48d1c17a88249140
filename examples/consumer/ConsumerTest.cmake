# cmake -DBUILD_DIR=<lineseg build> -DWORK=<scratch dir> -DSOURCE=<examples/consumer>
#       -DCXX=<compiler> -DIMAGE=<image> -DMODE=cmake|pkg-config|components -DEXPECT_REGEX=<re>
#       -P ConsumerTest.cmake
# Installs the lineseg build tree into WORK/prefix (`cmake --install`), then builds the user
# program examples/consumer against that prefix only with find_package (MODE=cmake), the
# evaluation program examples/consumer_eval with COMPONENTS scenegen eval (MODE=components,
# IMAGE is then its argument, a seed), or the
# C++ program of README (-DREADME=README.md) with pkg-config (MODE=pkg-config), and runs it
# on IMAGE; its output must match EXPECT_REGEX.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("$ ${ARGN}\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed with exit status ${rc}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
if(MODE STREQUAL "cmake" OR MODE STREQUAL "components")
  run(${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/build -G Ninja -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix})
  run(${CMAKE_COMMAND} --build ${WORK}/build)
  if(MODE STREQUAL "components")
    set(exe ${WORK}/build/consumer_eval)
  else()
    set(exe ${WORK}/build/consumer)
  endif()
else()
  file(GLOB_RECURSE pc_files ${prefix}/*/lineseg-segmenter.pc)
  list(GET pc_files 0 pc_file)
  get_filename_component(pc_dir ${pc_file} DIRECTORY)
  set(ENV{PKG_CONFIG_PATH} ${pc_dir})
  run(pkg-config --cflags --libs lineseg-segmenter)
  string(STRIP "${run_output}" flags)
  separate_arguments(flags UNIX_COMMAND "${flags}")
  # The program of README.md's "Segment your own images" (its cpp block), as written there.
  file(READ ${README} readme)
  string(FIND "${readme}" "## Segment your own images" at)
  string(SUBSTRING "${readme}" ${at} -1 readme)
  string(FIND "${readme}" "```cpp\n" begin)
  math(EXPR begin "${begin} + 7")
  string(SUBSTRING "${readme}" ${begin} -1 readme)
  string(FIND "${readme}" "```" end)
  string(SUBSTRING "${readme}" 0 ${end} program)
  file(WRITE ${WORK}/app.cc "${program}")
  set(exe ${WORK}/app)
  run(${CXX} -std=c++20 -O1 ${WORK}/app.cc -o ${exe} ${flags})
endif()
run(${exe} ${IMAGE})
if(NOT run_output MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "the output does not match '${EXPECT_REGEX}'")
endif()
