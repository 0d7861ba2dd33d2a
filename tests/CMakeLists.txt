# SPDX-License-Identifier: GPL-3.0-or-later
include(GoogleTest)

# Root of ../shared, for the corpus tests.
get_filename_component(MESHPRESS_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

add_executable(meshpress_unit_tests
  vertex_format_test.cc
)
target_link_libraries(meshpress_unit_tests PRIVATE meshpress::core meshpress::formats
  meshpress_warnings GTest::gtest GTest::gtest_main)
gtest_discover_tests(meshpress_unit_tests DISCOVERY_TIMEOUT 60)
