# SPDX-License-Identifier: GPL-3.0-or-later
# The format-free layers of the library, bottom up; each links only the layers below it.
meshpress_layer(base FOLDERS src/base
  SOURCES
    base/byte_io.cc
    base/file_io.cc
    base/json.cc
    base/page_buffer.cc
    base/status.cc)
target_link_libraries(meshpress_base PUBLIC Threads::Threads)

meshpress_layer(model FOLDERS src/model DEPENDS base
  SOURCES
    model/asset.cc
    model/bounds.cc
    model/compact.cc
    model/faces.cc
    model/vertex_format.cc
    model/skeleton.cc
    model/skeleton_pose.cc
    model/bone_link.cc
    model/material.cc
    model/web_material.cc)

meshpress_layer(geometry FOLDERS src/geometry DEPENDS base
  SOURCES
    geometry/triangulate.cc)
# CGAL (header-only, with GMP) is used by geometry/triangulate.cc alone; no public header
# includes it, so only GMP's link reaches the users of the library.
target_link_libraries(meshpress_geometry PRIVATE $<BUILD_INTERFACE:CGAL::CGAL>
  PkgConfig::MESHPRESS_GMP)

meshpress_layer(optimize FOLDERS src/records src/merge DEPENDS geometry model base
  SOURCES
    records/geometry_records.cc
    records/regions.cc
    records/triangle_records.cc
    merge/merge.cc)

meshpress_layer(diff FOLDERS src/diff DEPENDS model base
  SOURCES
    diff/bvh.cc
    diff/diff.cc
    diff/render.cc
    diff/skeleton_diff.cc
    diff/surface.cc
    diff/web_error.cc)

# The optimizer's loops (records, merge, the triangulation, the vertex removal it ends with)
# run 2-8% faster at -O3 than at RelWithDebInfo's -O2 (docs/benchmarks.md, optimizer section);
# the rest keeps the build type's level. Floating-point results are the same (no fast-math,
# no FMA contraction on the baseline instruction set).
set_source_files_properties(records/geometry_records.cc records/regions.cc
  records/triangle_records.cc merge/merge.cc geometry/triangulate.cc model/compact.cc PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:RelWithDebInfo,Release>:-O3>")
