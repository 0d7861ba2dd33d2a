# SPDX-License-Identifier: GPL-3.0-or-later
add_library(meshpress_samples STATIC sample_meshes.cc)
target_include_directories(meshpress_samples PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(meshpress_samples PUBLIC meshpress::model
  PRIVATE meshpress::warnings meshpress::sanitize)

add_executable(make_samples make_samples.cc)
target_link_libraries(make_samples PRIVATE meshpress_samples meshpress::formats
  meshpress::warnings meshpress::sanitize)
