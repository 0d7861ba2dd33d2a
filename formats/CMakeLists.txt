# SPDX-License-Identifier: GPL-3.0-or-later
# meshpress::formats: the file-format plug-ins and their registry.
add_library(meshpress_formats
  registry.cc
  ogre_binary/internal.cc
  ogre_binary/reader.cc
  ogre_binary/writer.cc
  ogre_binary/versions.cc
  ogre_xml/bulk.cc
  ogre_xml/reader.cc
  ogre_xml/text.cc
  ogre_xml/writer.cc
  max3ds/chunk_ids.cc
  max3ds/reader.cc
  max3ds/smoothing.cc
  max3ds/writer.cc
  draco/draco_mesh.cc
  draco/drc.cc
  gltf/glb.cc
  gltf/glb_check.cc
)
add_library(meshpress::formats ALIAS meshpress_formats)
target_include_directories(meshpress_formats PUBLIC ${PROJECT_SOURCE_DIR})
find_package(tinyxml2 REQUIRED)
find_package(FastFloat REQUIRED)
target_link_libraries(meshpress_formats PUBLIC meshpress::core
  PRIVATE meshpress_warnings tinyxml2::tinyxml2 FastFloat::fast_float)

# Draco (Debian's shared libdraco) for .drc and .glb; its glTF headers include Eigen and
# tinygltf. Only the Draco translation units (draco/*.cc, gltf/*.cc) see these headers.
find_package(draco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
target_link_libraries(meshpress_formats PRIVATE draco::draco Eigen3::Eigen)
target_compile_definitions(meshpress_formats PRIVATE
  MESHPRESS_VERSION_STRING="${PROJECT_VERSION}")
