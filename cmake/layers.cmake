# SPDX-License-Identifier: GPL-3.0-or-later
# One static library per layer, linked only downward (the layer table: docs/architecture.md
# and tools/check_includes.py, which checks the includes the link cannot see), and the
# umbrella meshpress::meshpress that links them all.

# meshpress::meshpress; its EXPORT_NAME is meshpress (the target name is the tool's).
add_library(meshpress_all INTERFACE)
add_library(meshpress::meshpress ALIAS meshpress_all)
set_target_properties(meshpress_all PROPERTIES EXPORT_NAME meshpress)

# meshpress_layer(<name> FOLDERS <folder>... SOURCES <file>... [DEPENDS <layer>...])
# Defines meshpress_<name> (meshpress::<name>): a static library of SOURCES whose public
# headers are every .h under FOLDERS (paths from the repository root, installed with the
# same spelling), which links the layers in DEPENDS publicly. The layers are declared bottom
# up; MESHPRESS_LAYERS keeps that order (cmake/install.cmake writes the link line from it).
function(meshpress_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "FOLDERS;SOURCES;DEPENDS")
  set(target meshpress_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(meshpress::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})

  set(headers "")
  foreach(folder IN LISTS ARG_FOLDERS)
    file(GLOB_RECURSE found CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/${folder}/*.h")
    list(APPEND headers ${found})
  endforeach()
  # The base directory is the repository root: "src/model/asset.h" here and installed.
  target_sources(${target} PUBLIC
    FILE_SET HEADERS BASE_DIRS "${PROJECT_SOURCE_DIR}" FILES ${headers})
  target_compile_features(${target} PUBLIC cxx_std_20)
  # Position-independent: the web plug-in module (formats/web_plugin.h) links the layers it
  # needs into a shared object. Without semantic interposition, -fPIC code inlines and calls
  # directly as -fPIE code does.
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -fno-semantic-interposition)

  list(TRANSFORM ARG_DEPENDS PREPEND meshpress:: OUTPUT_VARIABLE deps)
  target_link_libraries(${target} PUBLIC ${deps}
    PRIVATE $<BUILD_INTERFACE:meshpress::warnings> $<BUILD_INTERFACE:meshpress::sanitize>)
  target_link_libraries(meshpress_all INTERFACE ${target})
  set_property(GLOBAL APPEND PROPERTY MESHPRESS_LAYERS ${target})
endfunction()
