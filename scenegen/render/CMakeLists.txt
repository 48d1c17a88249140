# The OSMesa renderer. Links libOSMesa alone (never libGL: see the top-level CMakeLists).
lineseg_add_library(scenegen_render
  SOURCES renderer.cc shaders.cc projection.cc camera_effects.cc
  DEPS lineseg_core lineseg_scenegen_world glm::glm PkgConfig::OSMESA ${OpenCV_LIBS})
# The camera noise's sqrt vectorizes only when it need not set errno (its argument is never
# negative there, and nothing in the file reads errno).
set_source_files_properties(camera_effects.cc PROPERTIES COMPILE_OPTIONS -fno-math-errno)

lineseg_add_test(scenegen/render SOURCES projection_test.cc camera_effects_test.cc
                 DEPS lineseg_scenegen_render LABELS unit)
# The GL tests (label render). Renders the test corridor in child processes of render_hash
# (prints a hash of its image, ids and radiance, or the error and exit status 1) with
# different LP_NUM_THREADS and GALLIUM_DRIVER values.
add_executable(render_hash render_hash_main.cc)
target_link_libraries(render_hash PRIVATE lineseg_scenegen_testing)
lineseg_add_test(scenegen/render SUFFIX gl SOURCES renderer_test.cc
                 DEPS lineseg_scenegen_testing LABELS render)
if(LINESEG_BUILD_TESTS)
  target_compile_definitions(test_scenegen_render_gl PRIVATE
    RENDER_HASH_EXE="$<TARGET_FILE:render_hash>")
  add_dependencies(test_scenegen_render_gl render_hash)
endif()
