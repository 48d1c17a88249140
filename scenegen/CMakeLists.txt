# scenegen: see ARCHITECTURE.md. world -> scene -> groundtruth (render/ sits beside groundtruth).
lineseg_add_library(scenegen_world SOURCES world/world.cc DEPS lineseg_core glm::glm)
add_subdirectory(render)
