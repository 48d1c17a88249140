# The version header, generated into the build tree (core/version.h).
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/core/version.h @ONLY)

# core/ is three libraries so that the segmenter needs OpenCV, Eigen and nlohmann-json alone:
#   lineseg_core_base       geometry, JSON, atomic files, noise, option tables, processes
#                           (what segmenter/ links; installed with it);
#   lineseg_core_image_io   image files through OpenImageIO (core/image_io.h);
#   lineseg_core_polygon_ops  exact polygon booleans through Clipper (core/polygon_ops.h);
# and lineseg_core, all three: what the harness layers (scenegen/ and up) and tests link.
lineseg_add_library(core_base
  SOURCES geometry.cc file_io.cc json_io.cc noise.cc process.cc option_table.cc rasterize.cc
          progress.cc
  DEPS Eigen3::Eigen opencv_core opencv_imgproc nlohmann_json::nlohmann_json)
target_include_directories(lineseg_core_base PUBLIC
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)

if(LINESEG_BUILD_HARNESS_CORE)
  # libdeflate encodes the PNGs (core/png_encode.h); Debian's 1.14 has no CMake package.
  find_library(LINESEG_LIBDEFLATE NAMES deflate REQUIRED)
  find_path(LINESEG_LIBDEFLATE_INCLUDE libdeflate.h REQUIRED)
  lineseg_add_library(core_image_io SOURCES image_io.cc png_encode.cc
    DEPS lineseg_core_base opencv_imgproc OpenImageIO::OpenImageIO)
  target_link_libraries(lineseg_core_image_io PRIVATE ${LINESEG_LIBDEFLATE})
  target_include_directories(lineseg_core_image_io PRIVATE ${LINESEG_LIBDEFLATE_INCLUDE})
  lineseg_add_library(core_polygon_ops SOURCES polygon_ops.cc
    DEPS lineseg_core_base opencv_imgproc polyclipping::polyclipping)
  add_library(lineseg_core INTERFACE)
  target_link_libraries(lineseg_core INTERFACE
    lineseg_core_base lineseg_core_image_io lineseg_core_polygon_ops ${OpenCV_LIBS})
endif()

lineseg_add_test(core
  SOURCES geometry_test.cc polygon_ops_test.cc io_test.cc binary_image_test.cc
          disjoint_sets_test.cc timer_test.cc process_test.cc option_table_test.cc
          noise_test.cc progress_test.cc parallel_for_each_test.cc
  DEPS lineseg_core)
