# scenegen: see ARCHITECTURE.md. world -> scene -> groundtruth (render/ sits beside groundtruth).
lineseg_add_library(scenegen_world SOURCES world/world.cc DEPS lineseg_core glm::glm)
lineseg_add_library(scenegen_scene
  SOURCES scene/scene.cc scene/build_world.cc scene/random_scene.cc
  DEPS lineseg_scenegen_world)
lineseg_add_library(scenegen_groundtruth
  SOURCES groundtruth/groundtruth.cc groundtruth/gt_io.cc
  DEPS lineseg_scenegen_world)

lineseg_add_test(scenegen scene SOURCES scene/scene_test.cc DEPS lineseg_scenegen_scene)
lineseg_add_test(scenegen groundtruth SOURCES groundtruth/groundtruth_test.cc
  DEPS lineseg_scenegen_groundtruth lineseg_scenegen_scene)

add_subdirectory(render)
