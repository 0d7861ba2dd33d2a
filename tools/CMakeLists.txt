# SPDX-License-Identifier: GPL-3.0-or-later
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# meshpress::pipeline: the jobs (load, the core step, save) between the command line and the
# libraries; the diff job writes its picture with stb.
add_library(meshpress_pipeline STATIC
  pipeline/io.cc
  pipeline/pipeline.cc
  pipeline/publish.cc
  pipeline/report_json.cc
  pipeline/resolve.cc
)
add_library(meshpress::pipeline ALIAS meshpress_pipeline)
target_include_directories(meshpress_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(meshpress_pipeline PUBLIC meshpress::formats meshpress::core
  PRIVATE meshpress_warnings PkgConfig::STB)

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
# One translation unit: every command includes CLI11, whose header-only templates dominate the
# compile time (about 30 s per file under ASan+UBSan); compiled together they cost one file's.
set_target_properties(meshpress PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_link_libraries(meshpress PRIVATE meshpress::pipeline meshpress_warnings CLI11::CLI11)

if(MESHPRESS_FUZZ)
  add_subdirectory(fuzz)
endif()

if(MESHPRESS_BENCH)
  add_subdirectory(bench)
endif()
