# SPDX-License-Identifier: GPL-3.0-or-later
include(GoogleTest)

# Root of ../shared, for the corpus tests. The test programs read $MESHPRESS_CORPUS when it is
# set at run time (tests/test_util.h); the script tests take it from the configure-time
# environment.
get_filename_component(MESHPRESS_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
if(DEFINED ENV{MESHPRESS_CORPUS} AND NOT "$ENV{MESHPRESS_CORPUS}" STREQUAL "")
  set(MESHPRESS_CORPUS_DIR "$ENV{MESHPRESS_CORPUS}")
else()
  set(MESHPRESS_CORPUS_DIR "${MESHPRESS_SHARED_DIR}/corpus")
endif()
# Without the corpus every test that needs it is skipped; this one test says why, once.
add_test(NAME corpus COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/if_corpus.sh ${MESHPRESS_CORPUS_DIR} true)
set_tests_properties(corpus PROPERTIES SKIP_RETURN_CODE 77)

add_library(meshpress_test_util STATIC test_util.cc asset_testing.cc surface_checker.cc
  skeleton_corpus.cc)
target_include_directories(meshpress_test_util PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(meshpress_test_util PRIVATE
  MESHPRESS_SHARED_DIR="${MESHPRESS_SHARED_DIR}"
  MESHPRESS_BINARY="$<TARGET_FILE:meshpress>")
target_link_libraries(meshpress_test_util PUBLIC meshpress::meshpress GTest::gtest
  PRIVATE meshpress::warnings meshpress::sanitize)

# meshpress_test(name [NO_CORPUS] [COST n] sources...): COST orders a clean tree's first
# `ctest -j` run (higher first; later runs use the measured times), so that the long tests of
# the slow binaries do not start last and leave a core idle at the end. Without NO_CORPUS the
# program skips all its tests when the corpus is missing (its main() is corpus_main.cc).
function(meshpress_test name)
  cmake_parse_arguments(ARG "NO_CORPUS" "COST" "" ${ARGN})
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  if(ARG_NO_CORPUS)
    add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
    target_link_libraries(${name} PRIVATE GTest::gtest_main)
  else()
    add_executable(${name} ${ARG_UNPARSED_ARGUMENTS} corpus_main.cc)
  endif()
  target_link_libraries(${name} PRIVATE meshpress_test_util meshpress::warnings
    meshpress::sanitize GTest::gtest)
  # The registry loads the web plug-in module from the build tree (formats/web_plugin.h).
  add_dependencies(${name} meshpress_web)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900 COST ${ARG_COST})
endfunction()

meshpress_test(unit_tests NO_CORPUS vertex_format_test.cc scratch_test.cc output_test.cc)
meshpress_test(model_tests NO_CORPUS model_test.cc web_material_test.cc)
meshpress_test(ogre_binary_tests ogre_binary_corpus_test.cc ogre_binary_robustness_test.cc
  ogre_binary_legacy_test.cc)
add_dependencies(ogre_binary_tests meshpress)
meshpress_test(skeleton_tests COST 20 ogre_skeleton_test.cc ogre_skeleton_robustness_test.cc)
meshpress_test(cli_tests cli_test.cc)
add_dependencies(cli_tests meshpress)
# Skeletons through the command line and the pipeline (info, convert, diff, a mesh's link).
meshpress_test(skeleton_cli_tests skeleton_cli_test.cc)
target_link_libraries(skeleton_cli_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(skeleton_cli_tests meshpress)
meshpress_test(ogre_tools_tests ogre_tools_test.cc)
meshpress_test(ogre_xml_tests ogre_xml_test.cc)
add_dependencies(ogre_xml_tests meshpress)
meshpress_test(skeleton_xml_tests ogre_skeleton_xml_test.cc skeleton_scan_test.cc)
# skeleton_scan_test compares the fast path's tree with tinyxml2's DOM.
target_link_libraries(skeleton_xml_tests PRIVATE tinyxml2::tinyxml2)
meshpress_test(diff_tests COST 20 diff_test.cc)
target_link_libraries(diff_tests PRIVATE meshpress_samples PkgConfig::STB)
add_dependencies(diff_tests meshpress)

# .3ds: lib3ds (cmake/dependencies.cmake) only as a test oracle, in its own process.
set(MESHPRESS_LIB3DS_ORACLE "")
if(LIB3DS_LIBRARY AND LIB3DS_INCLUDE_DIR)
  enable_language(C)
  add_executable(lib3ds_oracle lib3ds_oracle.c)
  target_include_directories(lib3ds_oracle SYSTEM PRIVATE ${LIB3DS_INCLUDE_DIR})
  # An oracle of a foreign library: not instrumented by the sanitizer builds (it does not
  # link meshpress::sanitize).
  target_link_libraries(lib3ds_oracle PRIVATE ${LIB3DS_LIBRARY})
  set(MESHPRESS_LIB3DS_ORACLE "$<TARGET_FILE:lib3ds_oracle>")
else()
  message(WARNING "lib3ds not found (tools/install-deps.sh installs lib3ds-dev): the lib3ds "
                  "comparisons of max3ds_tests will fail")
endif()
meshpress_test(max3ds_tests COST 10 max3ds_testing.cc max3ds_corpus_test.cc max3ds_roundtrip_test.cc
  max3ds_smoothing_test.cc max3ds_robustness_test.cc max3ds_cli_test.cc max3ds_optimize_test.cc)
target_compile_definitions(max3ds_tests PRIVATE MESHPRESS_LIB3DS_ORACLE="${MESHPRESS_LIB3DS_ORACLE}")
add_dependencies(max3ds_tests meshpress)
target_link_libraries(max3ds_tests PRIVATE meshpress_samples)
if(TARGET lib3ds_oracle)
  add_dependencies(max3ds_tests lib3ds_oracle)
endif()
# Skeleton poses and the skeleton diff. Ogre 1.12 itself (OgreMain from libogre-1.12-dev,
# no render system) is the oracle of the poses, in its own process.
set(MESHPRESS_OGRE_SKELETON_ORACLE "")
pkg_check_modules(OGRE QUIET IMPORTED_TARGET OGRE)
if(OGRE_FOUND)
  add_executable(ogre_skeleton_oracle ogre_skeleton_oracle.cc)
  # An oracle of a foreign library: not instrumented by the sanitizer builds, and Ogre's
  # headers are not held to our warnings.
  target_link_libraries(ogre_skeleton_oracle PRIVATE PkgConfig::OGRE)
  set(MESHPRESS_OGRE_SKELETON_ORACLE "$<TARGET_FILE:ogre_skeleton_oracle>")
else()
  message(WARNING "OgreMain not found (tools/install-deps.sh installs libogre-1.12-dev): the "
                  "Ogre comparisons of skeleton_pose_tests will fail")
endif()
meshpress_test(skeleton_pose_tests skeleton_pose_test.cc skeleton_diff_test.cc)
target_compile_definitions(skeleton_pose_tests PRIVATE
  MESHPRESS_OGRE_SKELETON_ORACLE="${MESHPRESS_OGRE_SKELETON_ORACLE}")
if(TARGET ogre_skeleton_oracle)
  add_dependencies(skeleton_pose_tests ogre_skeleton_oracle)
endif()
# Material scripts: Ogre 1.12's script compiler (OgreMain, no render system, textures never
# loaded) is the oracle of the materials, in its own process.
set(MESHPRESS_OGRE_MATERIAL_ORACLE "")
if(OGRE_FOUND)
  add_executable(ogre_material_oracle ogre_material_oracle.cc)
  # An oracle of a foreign library: not instrumented by the sanitizer builds, and Ogre's
  # headers are not held to our warnings.
  target_link_libraries(ogre_material_oracle PRIVATE PkgConfig::OGRE)
  set(MESHPRESS_OGRE_MATERIAL_ORACLE "$<TARGET_FILE:ogre_material_oracle>")
endif()
# Material scripts: against Ogre's own compiler (the oracle above) and the spec's rules.
meshpress_test(material_tests COST 10 material_oracle_test.cc ogre_material_test.cc
  material_cli_test.cc material_resolution_test.cc material_publish_test.cc)
target_link_libraries(material_tests PRIVATE nlohmann_json::nlohmann_json
  meshpress::formats_web)  # formats/image, to compare the published textures
target_compile_definitions(material_tests PRIVATE MESHPRESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(material_tests meshpress)
target_compile_definitions(material_tests PRIVATE
  MESHPRESS_OGRE_MATERIAL_ORACLE="${MESHPRESS_OGRE_MATERIAL_ORACLE}")
if(TARGET ogre_material_oracle)
  add_dependencies(material_tests ogre_material_oracle)
endif()
meshpress_test(optimizer_tests COST 30 optimizer_test.cc optimizer_corpus_test.cc)
target_link_libraries(optimizer_tests PRIVATE meshpress_samples meshpress::pipeline)
# The web plug-in module: loaded only when needed, by its build's key (formats/web_plugin.h).
meshpress_test(web_plugin_tests NO_CORPUS web_plugin_test.cc)
target_link_libraries(web_plugin_tests PRIVATE meshpress_samples meshpress::formats
  ${CMAKE_DL_LIBS})
target_compile_definitions(web_plugin_tests PRIVATE
  MESHPRESS_BUILD_KEY="${meshpress_build_key}" MESHPRESS_WEB_MODULE="$<TARGET_FILE:meshpress_web>")
add_dependencies(web_plugin_tests meshpress)
# Web delivery: .drc/.glb, publish; draco_decoder, assimp and draco_transcoder as clients.
meshpress_test(web_tests COST 50 web_test.cc)
# The Draco encoder test calls Draco directly, and reads the glTF JSON.
target_link_libraries(web_tests PRIVATE meshpress_samples meshpress::pipeline
  meshpress::formats_web draco::draco
  Eigen3::Eigen nlohmann_json::nlohmann_json)
add_dependencies(web_tests meshpress)

# The pipeline layer; publish's reported error is also compared with tools/bench/glb_error's
# measurement when that benchmark tool is built (MESHPRESS_BENCH; not in the sanitizer build).
meshpress_test(pipeline_tests COST 20 pipeline_test.cc)
target_link_libraries(pipeline_tests PRIVATE meshpress::pipeline nlohmann_json::nlohmann_json)
if(TARGET glb_error)
  target_compile_definitions(pipeline_tests PRIVATE MESHPRESS_GLB_ERROR="$<TARGET_FILE:glb_error>")
  add_dependencies(pipeline_tests glb_error)
else()
  target_compile_definitions(pipeline_tests PRIVATE MESHPRESS_GLB_ERROR="")
  message(STATUS "tools/bench/glb_error is not built: pipeline_tests skips its comparison")
endif()

# The layer table (tools/check_includes.py): the tree passes, and a wrong include planted
# into a copy of it is named.
add_test(NAME include_check
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_includes.py ${PROJECT_SOURCE_DIR})
add_test(NAME include_check_catches
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_includes_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(include_check_catches PROPERTIES ENVIRONMENT "PYTHON=${Python3_EXECUTABLE}")

# The installed package: a program of its own, built with find_package(meshpress) and with
# pkg-config against `cmake --install` into a temporary prefix, optimizes a mesh to .glb.
# Not in the sanitizer and fuzzer builds, whose libraries need the instrumentation's runtime.
if(MESHPRESS_INSTALL AND NOT MESHPRESS_SANITIZE AND NOT MESHPRESS_FUZZ)
  add_test(NAME package
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/if_corpus.sh ${MESHPRESS_CORPUS_DIR}
      ${CMAKE_CURRENT_SOURCE_DIR}/package/run.sh ${PROJECT_BINARY_DIR}
      ${MESHPRESS_CORPUS_DIR}/ogre/models_column.mesh)
  set_tests_properties(package PROPERTIES ENVIRONMENT "CXX=${CMAKE_CXX_COMPILER}" TIMEOUT 300
    SKIP_RETURN_CODE 77)
endif()

add_subdirectory(browser)

# formats/image (the glTF publisher's textures): fixtures encoded with libsquish and Debian's
# stb_image_write, Debian's stb_image (libstb.so, not our copy) and libsquish as the oracles of
# the corpus images, zlib for the CRCs of hand-made PNG chunks.
meshpress_test(image_tests image_test.cc)
target_link_libraries(image_tests PRIVATE meshpress::formats_web Squish::Squish PkgConfig::STB
  ZLIB::ZLIB)
