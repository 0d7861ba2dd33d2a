# SPDX-License-Identifier: GPL-3.0-or-later
# meshpress::core: base, model (and later records, merge, diff). Knows no file format.
add_library(meshpress_core
  base/byte_io.cc
  base/file_io.cc
  base/json.cc
  base/status.cc
  diff/bvh.cc
  diff/diff.cc
  diff/render.cc
  diff/surface.cc
  model/asset.cc
  model/vertex_format.cc
)
add_library(meshpress::core ALIAS meshpress_core)
target_include_directories(meshpress_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(meshpress_core PUBLIC Threads::Threads PRIVATE meshpress_warnings)
