# The OSMesa renderer. Links libOSMesa alone (never libGL: see the top-level CMakeLists).
lineseg_add_library(render
  SOURCES renderer.cc shaders.cc projection.cc camera_effects.cc
  DEPS lineseg_core lineseg_scenegen_world glm::glm PkgConfig::OSMESA ${OpenCV_LIBS})

# Hand-built worlds shared by the tests, the determinism helper and the benchmark.
lineseg_add_library(render_test_worlds SOURCES test_worlds.cc DEPS lineseg_render)

# Renders the test corridor and prints a hash of its image, ids and radiance (or the
# error and exit status 1): run by render_test in child processes with different
# LP_NUM_THREADS and GALLIUM_DRIVER values.
add_executable(render_hash render_hash_main.cc)
target_link_libraries(render_hash PRIVATE lineseg_render_test_worlds)

lineseg_add_test(scenegen/render projection SOURCES projection_test.cc DEPS lineseg_render
                 LABELS unit)
lineseg_add_test(scenegen/render camera_effects SOURCES camera_effects_test.cc
                 DEPS lineseg_render LABELS unit)
lineseg_add_test(scenegen/render renderer SOURCES renderer_test.cc
                 DEPS lineseg_render_test_worlds LABELS render)
if(LINESEG_BUILD_TESTS)
  target_compile_definitions(test_scenegen_render_renderer PRIVATE
    RENDER_HASH_EXE="$<TARGET_FILE:render_hash>")
  add_dependencies(test_scenegen_render_renderer render_hash)
endif()
