# SPDX-License-Identifier: GPL-3.0-or-later
# `cmake --install`: the static libraries, their headers in <prefix>/include/meshpress with
# the tree's layout (a user includes "src/model/asset.h" as we do), the tool, the CMake
# package (find_package(meshpress): targets meshpress::*) and meshpress.pc.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(meshpress_layers GLOBAL PROPERTY MESHPRESS_LAYERS)
set(meshpress_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/meshpress")

install(TARGETS ${meshpress_layers} meshpress_all EXPORT meshpressTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  FILE_SET HEADERS DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/meshpress")
# The web plug-in module, where the loader looks (formats/web_plugin.h): every program that
# uses meshpress::formats for .drc/.glb loads it, so it is installed with the libraries.
install(TARGETS meshpress_web LIBRARY DESTINATION "${meshpress_web_dir}")
if(MESHPRESS_TOOLS)
  install(TARGETS meshpress RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()

install(EXPORT meshpressTargets NAMESPACE meshpress:: DESTINATION "${meshpress_cmake_dir}")
configure_package_config_file(cmake/meshpressConfig.cmake.in
  "${PROJECT_BINARY_DIR}/meshpressConfig.cmake" INSTALL_DESTINATION "${meshpress_cmake_dir}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/meshpressConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/meshpressConfig.cmake"
  "${PROJECT_BINARY_DIR}/meshpressConfigVersion.cmake" DESTINATION "${meshpress_cmake_dir}")

# meshpress.pc: the libraries in link order (users first: the reverse of the declaration
# order), and a prefix relative to the file itself, so that `cmake --install --prefix`
# anywhere gives a working file.
set(MESHPRESS_PC_LIBS "")
foreach(layer IN LISTS meshpress_layers)
  set(MESHPRESS_PC_LIBS "-l${layer} ${MESHPRESS_PC_LIBS}")
endforeach()
string(STRIP "${MESHPRESS_PC_LIBS}" MESHPRESS_PC_LIBS)
set(pc_dir "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
string(REGEX REPLACE "[^/]+" ".." MESHPRESS_PC_PREFIX "${pc_dir}")
set(MESHPRESS_PC_PREFIX "\${pcfiledir}/${MESHPRESS_PC_PREFIX}")
configure_file(meshpress.pc.in "${PROJECT_BINARY_DIR}/meshpress.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/meshpress.pc" DESTINATION "${pc_dir}")
