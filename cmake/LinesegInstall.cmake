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


# --- Components: lineseg::scenegen and lineseg::eval ------------------------------------------
#   find_package(lineseg CONFIG REQUIRED COMPONENTS scenegen eval)
#   LIBDIR/liblineseg_scenegen.a   the corridor renderer, its scenes and exact ground truth,
#                                  image files and polygon booleans (core/image_io,
#                                  core/polygon_ops); needs OSMesa, GLM, OpenImageIO, Clipper
#   LIBDIR/liblineseg_eval.a       metrics, suite / line / vanishing-point evaluation, the
#                                  oracle, speed comparison and the baselines (registry)
#   PREFIX/include/lineseg/scenegen/scenegen.h, .../eval/eval.h  their umbrella headers
# Each is one static library made of its folder libraries' objects, like the segmenter's,
# and links the one below it (eval -> scenegen -> segmenter), so no object is in two.
# Walks the link graph from `roots`: the lineseg_* static libraries it reaches that are
# not in `exclude` (their objects) into ${out_parts}, everything else it links (imported
# targets of the dependencies) into ${out_external}.
function(_lineseg_collect_parts roots exclude out_parts out_external)
  set(_todo ${roots})
  set(_parts "")
  set(_ext "")
  set(_seen "")
  while(_todo)
    list(POP_FRONT _todo _target)
    if(_target IN_LIST _seen)
      continue()
    endif()
    list(APPEND _seen ${_target})
    get_target_property(_type ${_target} TYPE)
    if(_type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(_deps ${_target} INTERFACE_LINK_LIBRARIES)
    else()
      get_target_property(_deps ${_target} LINK_LIBRARIES)
      if(NOT _target IN_LIST exclude)
        list(APPEND _parts ${_target})
      endif()
    endif()
    foreach(_dep IN LISTS _deps)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" _dep "${_dep}")
      if(_dep MATCHES "^lineseg_")
        if(NOT _dep IN_LIST exclude)
          list(APPEND _todo ${_dep})
        endif()
      elseif(_dep AND NOT _dep MATCHES "^\\$<")
        list(APPEND _ext ${_dep})
      endif()
    endforeach()
  endwhile()
  list(REMOVE_DUPLICATES _ext)
  set(${out_parts} ${_parts} PARENT_SCOPE)
  set(${out_external} ${_ext} PARENT_SCOPE)
endfunction()

# One component: library lineseg_package_<name> exported as lineseg::<name> in
# linseg<Name>Targets.cmake, linking `below` (the package targets it builds on).
function(_lineseg_add_component name roots exclude below)
  _lineseg_collect_parts("${roots}" "${exclude}" _parts _external)
  add_library(lineseg_package_${name} STATIC)
  foreach(_part IN LISTS _parts)
    target_sources(lineseg_package_${name} PRIVATE $<TARGET_OBJECTS:${_part}>)
  endforeach()
  target_link_libraries(lineseg_package_${name} INTERFACE ${below} ${_external})
  target_include_directories(lineseg_package_${name} INTERFACE
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(lineseg_package_${name} PROPERTIES LINKER_LANGUAGE CXX
    EXPORT_NAME ${name} OUTPUT_NAME lineseg_${name})
  string(SUBSTRING ${name} 0 1 _first)
  string(TOUPPER ${_first} _first)
  string(SUBSTRING ${name} 1 -1 _rest)
  install(TARGETS lineseg_package_${name} EXPORT lineseg${_first}${_rest}Targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT lineseg${_first}${_rest}Targets NAMESPACE lineseg::
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lineseg)
  set(LINESEG_COMPONENT_PARTS_${name} ${_parts} PARENT_SCOPE)
endfunction()

set(LINESEG_HEADER_START "lineseg/lineseg.h")
if(LINESEG_BUILD_SCENEGEN)
  _lineseg_add_component(scenegen "lineseg_scenegen_views" "${LINESEG_SEGMENTER_PARTS}"
                         lineseg_segmenter)
  list(APPEND LINESEG_HEADER_START "scenegen/scenegen.h")
endif()
if(LINESEG_BUILD_EVAL)
  _lineseg_add_component(eval
    "lineseg_eval_suite;lineseg_eval_line_eval;lineseg_eval_vp_eval;lineseg_eval_speed"
    "${LINESEG_SEGMENTER_PARTS};${LINESEG_COMPONENT_PARTS_scenegen}"
    "lineseg_package_scenegen")
  list(APPEND LINESEG_HEADER_START "eval/eval.h")
endif()
install(CODE "
  set(LINESEG_HEADER_START \"${LINESEG_HEADER_START}\")
  set(LINESEG_HEADER_ROOTS \"${PROJECT_SOURCE_DIR};${PROJECT_BINARY_DIR}/generated\")
  set(LINESEG_HEADER_DEST \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_INCLUDEDIR}\")
  include(\"${PROJECT_SOURCE_DIR}/cmake/InstallHeaders.cmake\")")
