# cmake -DBUILD_DIR=<lineseg build> -DWORK=<scratch dir> -DSOURCE_DIR=<lineseg source>
#       -DIMAGE=<image> -DPYTHON=<python3> -P InstalledTreeTest.cmake
# The install tree is relocatable: installed into WORK/prefix and then moved to WORK/moved,
#   - no installed binary holds the source or the build path,
#   - the moved CLI runs (--version; segment IMAGE) and finds its data beside itself (a
#     request that reads the data folder: report with a bad --methods fails on the method),
#     and without its share/lineseg it says where it looked,
#   - the moved Python module imports from PREFIX/lib/python3.X/dist-packages.
function(run)
  cmake_parse_arguments(ARG "" "EXPECT_RC;EXPECT_REGEX" "COMMAND" ${ARGN})
  execute_process(COMMAND ${ARG_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("$ ${ARG_COMMAND}\n${out}${err}")
  if(NOT ARG_EXPECT_RC)
    set(ARG_EXPECT_RC 0)
  endif()
  if(NOT rc STREQUAL "${ARG_EXPECT_RC}")
    message(FATAL_ERROR "expected exit status ${ARG_EXPECT_RC}, got ${rc}")
  endif()
  if(ARG_EXPECT_REGEX AND NOT "${out}${err}" MATCHES "${ARG_EXPECT_REGEX}")
    message(FATAL_ERROR "output does not match '${ARG_EXPECT_REGEX}'")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK})
run(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix)
file(RENAME ${WORK}/prefix ${WORK}/moved)
set(prefix ${WORK}/moved)

file(GLOB_RECURSE binaries ${prefix}/bin/* ${prefix}/lib/*.a ${prefix}/lib/*.so)
list(LENGTH binaries n)
if(n LESS 3)
  message(FATAL_ERROR "expected the CLI, the library and the Python module, found: ${binaries}")
endif()
foreach(path IN ITEMS "${SOURCE_DIR}" "${BUILD_DIR}")
  foreach(binary IN LISTS binaries)
    file(STRINGS ${binary} hits REGEX "${path}" LIMIT_COUNT 3)
    if(hits)
      message(FATAL_ERROR "${binary} holds the path ${path}: ${hits}")
    endif()
  endforeach()
endforeach()
message("no source or build path in: ${binaries}")

run(COMMAND ${prefix}/bin/lineseg --version EXPECT_REGEX "^lineseg [0-9]+\\.[0-9]+\\.[0-9]+\n")
run(COMMAND ${prefix}/bin/lineseg segment ${IMAGE} --out ${WORK}/out
    EXPECT_REGEX "[1-9][0-9]* lines, [1-9][0-9]* regions")
run(COMMAND ${prefix}/bin/lineseg report --quick --out ${WORK}/report --methods nosuch
    EXPECT_RC 1 EXPECT_REGEX "unknown method 'nosuch'")
file(RENAME ${prefix}/share/lineseg ${prefix}/share/lineseg-away)
run(COMMAND ${prefix}/bin/lineseg report --quick --out ${WORK}/report
    EXPECT_RC 1 EXPECT_REGEX "set LINESEG_DATA_DIR")
run(COMMAND ${CMAKE_COMMAND} -E env LINESEG_DATA_DIR=${prefix}/share/lineseg-away
            ${prefix}/bin/lineseg report --quick --out ${WORK}/report --methods nosuch
    EXPECT_RC 1 EXPECT_REGEX "unknown method 'nosuch'")

file(GLOB site ${prefix}/lib/python3*/dist-packages)
run(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site}
            ${PYTHON} -c "print(__import__('lineseg').__file__, __import__('lineseg').__version__)"
    EXPECT_REGEX "^${site}/lineseg[^ ]*\\.so [0-9]")
