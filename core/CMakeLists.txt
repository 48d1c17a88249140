lineseg_add_library(core
  SOURCES geometry.cc polygon_ops.cc file_io.cc json_io.cc image_io.cc noise.cc
  DEPS Eigen3::Eigen ${OpenCV_LIBS} OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
       polyclipping::polyclipping)

lineseg_add_test(core geometry SOURCES geometry_test.cc polygon_ops_test.cc DEPS lineseg_core)
lineseg_add_test(core io SOURCES io_test.cc DEPS lineseg_core)
lineseg_add_test(core binary_image SOURCES binary_image_test.cc DEPS lineseg_core)
lineseg_add_test(core noise SOURCES noise_test.cc DEPS lineseg_core)
