# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(meshpress
  meshpress/main.cc
  meshpress/cli.cc
  meshpress/cmd_convert.cc
  meshpress/cmd_info.cc
  meshpress/cmd_diff.cc
  meshpress/cmd_optimize.cc
  meshpress/cmd_publish.cc
  meshpress/cmd_records.cc
)
target_compile_definitions(meshpress PRIVATE MESHPRESS_VERSION="${PROJECT_VERSION}")
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
target_link_libraries(meshpress PRIVATE meshpress::formats meshpress::core meshpress_warnings
  CLI11::CLI11 PkgConfig::STB)

if(MESHPRESS_FUZZ)
  add_subdirectory(fuzz)
endif()

add_subdirectory(bench)
