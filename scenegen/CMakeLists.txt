# scenegen: see ARCHITECTURE.md. world -> scene -> groundtruth (render/ sits beside groundtruth).
lineseg_add_library(scenegen_world SOURCES world/world.cc DEPS lineseg_core glm::glm)
lineseg_add_library(scenegen_scene
  SOURCES scene/scene.cc scene/build_world.cc scene/random_scene.cc scene/scene_facts.cc
  DEPS lineseg_scenegen_world)
lineseg_add_library(scenegen_groundtruth
  SOURCES groundtruth/groundtruth.cc groundtruth/gt_io.cc
  DEPS lineseg_scenegen_world)

lineseg_add_test(scenegen/scene SOURCES scene/scene_test.cc scene/scene_facts_test.cc
  DEPS lineseg_scenegen_scene)
lineseg_add_test(scenegen/groundtruth SOURCES groundtruth/groundtruth_test.cc
  DEPS lineseg_scenegen_groundtruth lineseg_scenegen_scene)

add_subdirectory(render)

# Test-only: hand-built worlds shared by the tests, the determinism helper and the benchmark.
lineseg_add_library(scenegen_testing SOURCES testing/test_worlds.cc DEPS lineseg_scenegen_render)

# One view = render + ground truth + files (what `lineseg render` runs per scene).
lineseg_add_library(scenegen_views SOURCES views/views.cc
  DEPS lineseg_scenegen_render lineseg_scenegen_scene lineseg_scenegen_groundtruth)
lineseg_add_test(scenegen/views SOURCES views/views_test.cc DEPS lineseg_scenegen_views
  LABELS render TIMEOUT 300)
if(LINESEG_BUILD_TESTS)
  target_compile_definitions(test_scenegen_views PRIVATE LINESEG_EXE="$<TARGET_FILE:lineseg>")
endif()
