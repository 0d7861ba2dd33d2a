# SPDX-License-Identifier: GPL-3.0-or-later
if(MESHPRESS_TOOLS)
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
  # One translation unit: every command includes CLI11, whose header-only templates dominate
  # the compile time (about 30 s per file under ASan+UBSan); compiled together they cost one
  # file's.
  set_target_properties(meshpress PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  target_link_libraries(meshpress PRIVATE meshpress::meshpress meshpress::warnings
    meshpress::sanitize CLI11::CLI11)
  # Not linked: loaded by the registry when a job reads or writes .drc/.glb (web_plugin.h).
  add_dependencies(meshpress meshpress_web)
endif()

if(MESHPRESS_FUZZ)
  add_subdirectory(fuzz)
endif()

if(MESHPRESS_BENCH)
  add_subdirectory(bench)
endif()
