# Installing lineseg: the segmenter library, its headers, a CMake package and a pkg-config
# file. Included at the end of the top-level CMakeLists.txt, once every target exists.
#
# Install tree (PREFIX = CMAKE_INSTALL_PREFIX, LIBDIR = CMAKE_INSTALL_LIBDIR):
#   PREFIX/include/lineseg/lineseg.h           the public API (the umbrella header)
#   PREFIX/include/lineseg/{core,segmenter}/   the headers it includes, nothing more
#   LIBDIR/liblineseg_segmenter.a              core_base + the ten stages + pipeline + api
#   LIBDIR/cmake/lineseg/                      find_package(lineseg): target lineseg::segmenter
#   LIBDIR/pkgconfig/lineseg-segmenter.pc      pkg-config --cflags --libs lineseg-segmenter
#   LIBDIR/python3/dist-packages/lineseg*.so   the Python module (python/CMakeLists.txt)
#
# One combined static library rather than the per-folder ones: a user links one file (the
# pkg-config line is one -l, the link order of twelve libraries is not theirs to know), and
# the folder libraries stay internal (their names and cuts may change without touching any
# user). It is made from the folder libraries' own objects (no second compile), collected
# by walking lineseg_api's link dependencies, so a stage library added under segmenter/ is
# in it without an edit here. The walk also guards the promise that the segmenter needs
# OpenCV, Eigen and nlohmann-json alone.
#
# Headers: the tree's includes are repository-relative ("core/geometry.h"), which would put
# generic names on a user's include path. The headers lineseg.h reaches are installed under
# include/lineseg/ with those includes rewritten to "lineseg/core/geometry.h", so the one
# include directory a user needs is PREFIX/include.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(_todo lineseg_api)
set(LINESEG_SEGMENTER_PARTS "")
set(_external "")
while(_todo)
  list(POP_FRONT _todo _target)
  if(_target IN_LIST LINESEG_SEGMENTER_PARTS)
    continue()
  endif()
  list(APPEND LINESEG_SEGMENTER_PARTS ${_target})
  get_target_property(_deps ${_target} LINK_LIBRARIES)
  foreach(_dep IN LISTS _deps)
    if(_dep MATCHES "^lineseg_")
      list(APPEND _todo ${_dep})
    elseif(_dep MATCHES "^(opencv_core|opencv_imgproc|Eigen3::Eigen|nlohmann_json::nlohmann_json|Threads::Threads)$")
      list(APPEND _external ${_dep})
    elseif(_dep)
      message(FATAL_ERROR "${_target} links ${_dep}: the segmenter library may need only "
        "OpenCV core/imgproc, Eigen and nlohmann-json (segmenter libraries link "
        "lineseg_core_base, not lineseg_core; see cmake/LinesegInstall.cmake)")
    endif()
  endforeach()
endwhile()
list(REMOVE_DUPLICATES _external)

# Position-independent, so that the Python module (a shared object) and a user's shared
# library can link it. (Only these: the harness libraries keep the flags, and the ccache
# entries, they had.)
add_library(lineseg_segmenter STATIC)
foreach(_part IN LISTS LINESEG_SEGMENTER_PARTS)
  set_target_properties(${_part} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_sources(lineseg_segmenter PRIVATE $<TARGET_OBJECTS:${_part}>)
endforeach()
target_link_libraries(lineseg_segmenter INTERFACE ${_external} Threads::Threads)
target_include_directories(lineseg_segmenter INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(lineseg_segmenter INTERFACE cxx_std_20)
set_target_properties(lineseg_segmenter PROPERTIES LINKER_LANGUAGE CXX EXPORT_NAME segmenter)

install(TARGETS lineseg_segmenter EXPORT linesegTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT linesegTargets NAMESPACE lineseg::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lineseg)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/linesegConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/linesegConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lineseg)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/linesegConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/linesegConfig.cmake
              ${PROJECT_BINARY_DIR}/package/linesegConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lineseg)

# pkg-config: relocatable (prefix from the .pc file's own place).
file(RELATIVE_PATH _pc_to_prefix "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" _pc_to_prefix "${_pc_to_prefix}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/lineseg-segmenter.pc.in
  ${PROJECT_BINARY_DIR}/package/lineseg-segmenter.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/package/lineseg-segmenter.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

install(CODE "
  set(LINESEG_HEADER_ROOTS \"${PROJECT_SOURCE_DIR};${PROJECT_BINARY_DIR}/generated\")
  set(LINESEG_HEADER_DEST \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_INCLUDEDIR}\")
  include(\"${PROJECT_SOURCE_DIR}/cmake/InstallHeaders.cmake\")")
