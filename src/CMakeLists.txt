# SPDX-License-Identifier: GPL-3.0-or-later
# meshpress::core: base, model, records, merge (and later diff). Knows no file format.
add_library(meshpress_core
  base/byte_io.cc
  base/file_io.cc
  base/json.cc
  base/status.cc
  diff/bvh.cc
  diff/diff.cc
  diff/render.cc
  diff/surface.cc
  diff/web_error.cc
  model/asset.cc
  model/vertex_format.cc
  records/triangle_records.cc
  merge/merge.cc
  merge/triangulate.cc
)
add_library(meshpress::core ALIAS meshpress_core)
target_include_directories(meshpress_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(meshpress_core PUBLIC Threads::Threads PRIVATE meshpress_warnings)

# CGAL (header-only, with GMP/MPFR) is used by merge/triangulate.cc alone; no public header
# includes it.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
target_link_libraries(meshpress_core PRIVATE CGAL::CGAL)

# The optimizer's loops (records, merge, the triangulation) run 2-8% faster at -O3 than at
# RelWithDebInfo's -O2 (docs/benchmarks.md, optimizer section); the rest keeps the build
# type's level. Floating-point results are the same (no fast-math, no FMA contraction on
# the baseline instruction set).
set_source_files_properties(records/triangle_records.cc merge/merge.cc merge/triangulate.cc
  PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:RelWithDebInfo,Release>:-O3>")
