# SPDX-License-Identifier: GPL-3.0-or-later
# meshpress::formats: the file-format plug-ins and their registry, on the model alone.
meshpress_layer(formats FOLDERS formats DEPENDS model base
  SOURCES
    registry.cc
    ogre_binary/internal.cc
    ogre_binary/reader.cc
    ogre_binary/writer.cc
    ogre_binary/versions.cc
    ogre_xml/bulk.cc
    ogre_xml/reader.cc
    ogre_xml/text.cc
    ogre_xml/writer.cc
    ogre_xml/skeleton_reader.cc
    ogre_xml/skeleton_scan.cc
    ogre_xml/skeleton_writer.cc
    ogre_xml/skeleton_dialect.cc
    ogre_skeleton/internal.cc
    ogre_skeleton/reader.cc
    ogre_skeleton/writer.cc
    max3ds/chunk_ids.cc
    max3ds/reader.cc
    max3ds/smoothing.cc
    max3ds/writer.cc
    draco/draco_mesh.cc
    drc/drc.cc
    gltf/glb.cc
    gltf/glb_check.cc)

# Ogre XML: tinyxml2 and fast_float. Web (.drc, .glb): Debian's shared libdraco, whose glTF
# headers include Eigen and tinygltf; the glTF JSON through nlohmann_json. The header-only
# ones are needed only to compile this library, not to link its users.
target_link_libraries(meshpress_formats PRIVATE tinyxml2::tinyxml2 draco::draco
  $<BUILD_INTERFACE:FastFloat::fast_float> $<BUILD_INTERFACE:Eigen3::Eigen>
  $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_compile_definitions(meshpress_formats PRIVATE
  MESHPRESS_VERSION_STRING="${PROJECT_VERSION}")
