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
    ogre_material/reader.cc
    ogre_material/script_tree.cc
    ogre_material/writer.cc
    draco/error_bound.cc
    drc/probe.cc
    gltf/probe.cc
    web_plugin_loader.cc)

# Ogre XML: tinyxml2 and fast_float (header-only: needed only to compile this library, not
# to link its users). The web formats' read and write are in the plug-in module below, which
# web_plugin_loader.cc opens with dlopen.
target_link_libraries(meshpress_formats PRIVATE tinyxml2::tinyxml2 ${CMAKE_DL_LIBS}
  $<BUILD_INTERFACE:FastFloat::fast_float>)

# The web plug-ins (.drc, .glb) on Debian's shared libdraco, whose glTF headers include
# Eigen and tinygltf; the glTF JSON through nlohmann_json. A static library of their own, for
# the module and for the tests, fuzzers and benchmarks that call them directly. Position-
# independent, like the layers under it, because the module is a shared object.
add_library(meshpress_formats_web STATIC
  draco/draco_mesh.cc
  drc/drc.cc
  gltf/glb.cc
  gltf/glb_check.cc
  image/dds.cc
  image/image.cc
  image/png_encode.cc
  image/stb_decode.cc
  image/web_formats.cc)
add_library(meshpress::formats_web ALIAS meshpress_formats_web)
# The textures (formats/image), only a .glb needs them, so they are the module's too:
# libsquish for the DDS blocks, libpng to encode PNG, zlib for the CRCs of the PNG files
# passed through; stb_image is compiled into image/stb_decode.cc from its header
# (<stb/stb_image.h>, cmake/dependencies.cmake), so no library of its own.
target_link_libraries(meshpress_formats_web PUBLIC meshpress::formats draco::draco
  Squish::Squish PNG::PNG ZLIB::ZLIB
  PRIVATE meshpress::warnings meshpress::sanitize Eigen3::Eigen nlohmann_json::nlohmann_json)
set_target_properties(meshpress_formats_web PROPERTIES POSITION_INDEPENDENT_CODE ON)

# meshpress_web.so, the module (web_plugin.h): the web plug-ins with their own copies of the
# model and base layers, every symbol hidden but the entry point, so that nothing in it
# interposes on the program that loads it. Built where the loader's first rule finds it
# from the build tree's programs (build/tools, build/tests: ../<libdir>/meshpress/).
add_library(meshpress_web MODULE web_plugin.cc)
target_link_libraries(meshpress_web PRIVATE meshpress_formats_web meshpress::warnings
  meshpress::sanitize)
# -z defs: every symbol resolved at link time (clang's fuzzer runtime is the executables'
# own, so not there).
target_link_options(meshpress_web PRIVATE -Wl,--exclude-libs,ALL
  $<$<NOT:$<BOOL:${MESHPRESS_FUZZ}>>:-Wl,-z,defs>)
set_target_properties(meshpress_web PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${meshpress_web_dir}")

# The loader and the module agree on the build (web_plugin.h, AbiKey).
foreach(target meshpress_formats meshpress_formats_web meshpress_web)
  target_compile_definitions(${target} PRIVATE MESHPRESS_BUILD_KEY="${meshpress_build_key}"
    MESHPRESS_VERSION_STRING="${PROJECT_VERSION}")
endforeach()
target_compile_definitions(meshpress_formats PRIVATE
  MESHPRESS_WEB_PLUGIN_RELATIVE="${meshpress_web_dir}/meshpress_web.so"
  MESHPRESS_WEB_PLUGIN_BUILD="$<TARGET_FILE:meshpress_web>"
  MESHPRESS_WEB_PLUGIN_INSTALLED="${CMAKE_INSTALL_FULL_LIBDIR}/meshpress/meshpress_web.so")
