# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark helpers (run by the scripts beside them, never by the tests).
find_package(tinyxml2 REQUIRED)
add_executable(xml_parse_only xml_parse_only.cc)
target_link_libraries(xml_parse_only PRIVATE meshpress::core tinyxml2::tinyxml2 meshpress_warnings)
add_executable(diff_speed diff_speed.cc)
target_link_libraries(diff_speed PRIVATE meshpress::core meshpress_warnings)
find_library(MESHOPTIMIZER_LIBRARY meshoptimizer)
if(MESHOPTIMIZER_LIBRARY)
  add_executable(optimize_compare optimize_compare.cc)
  target_link_libraries(optimize_compare PRIVATE meshpress::formats meshpress::core
    ${MESHOPTIMIZER_LIBRARY} meshpress_warnings)
endif()
add_executable(optimize_scale optimize_scale.cc)
target_link_libraries(optimize_scale PRIVATE meshpress_samples meshpress::core meshpress_warnings)
# glb_error: decodes plain, meshopt- and Draco-compressed .glb (publish, gltfpack, draco_transcoder)
# and measures each against its original with src/diff; needs meshoptimizer, Draco and
# nlohmann-json (tools/bench/publish_size.sh).
find_package(draco QUIET)
find_package(nlohmann_json QUIET)
if(MESHOPTIMIZER_LIBRARY AND draco_FOUND AND nlohmann_json_FOUND)
  add_executable(glb_error glb_error.cc)
  target_link_libraries(glb_error PRIVATE meshpress::formats meshpress::core draco::draco
    nlohmann_json::nlohmann_json ${MESHOPTIMIZER_LIBRARY} meshpress_warnings)
endif()
