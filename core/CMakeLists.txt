# The version header, generated into the build tree (core/version.h).
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/core/version.h @ONLY)

lineseg_add_library(core
  SOURCES geometry.cc polygon_ops.cc file_io.cc json_io.cc image_io.cc noise.cc process.cc option_table.cc
  DEPS Eigen3::Eigen ${OpenCV_LIBS} OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
       polyclipping::polyclipping)
target_include_directories(lineseg_core PUBLIC ${PROJECT_BINARY_DIR}/generated)

lineseg_add_test(core
  SOURCES geometry_test.cc polygon_ops_test.cc io_test.cc binary_image_test.cc
          disjoint_sets_test.cc timer_test.cc process_test.cc option_table_test.cc
          noise_test.cc
  DEPS lineseg_core)
