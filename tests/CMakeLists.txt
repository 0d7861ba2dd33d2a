# SPDX-License-Identifier: GPL-3.0-or-later
include(GoogleTest)

# Root of ../shared, for the corpus tests.
get_filename_component(MESHPRESS_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

add_library(meshpress_test_util STATIC test_util.cc asset_testing.cc surface_checker.cc)
target_include_directories(meshpress_test_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(meshpress_test_util PRIVATE
  MESHPRESS_SHARED_DIR="${MESHPRESS_SHARED_DIR}"
  MESHPRESS_BINARY="$<TARGET_FILE:meshpress>")
target_link_libraries(meshpress_test_util PUBLIC meshpress::core meshpress::formats
  GTest::gtest PRIVATE meshpress_warnings)

function(meshpress_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE meshpress_test_util meshpress_warnings GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
endfunction()

meshpress_test(unit_tests vertex_format_test.cc)
meshpress_test(ogre_binary_tests ogre_binary_corpus_test.cc ogre_binary_robustness_test.cc)
add_dependencies(ogre_binary_tests meshpress)
meshpress_test(cli_tests cli_test.cc)
add_dependencies(cli_tests meshpress)
meshpress_test(ogre_tools_tests ogre_tools_test.cc)
meshpress_test(optimizer_tests optimizer_test.cc optimizer_corpus_test.cc)
target_link_libraries(optimizer_tests PRIVATE meshpress_samples)
