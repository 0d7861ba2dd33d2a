# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark helpers (run by the scripts beside them, never by the tests).
function(meshpress_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE meshpress::warnings meshpress::sanitize)
endfunction()

meshpress_bench(xml_parse_only xml_parse_only.cc)
target_link_libraries(xml_parse_only PRIVATE meshpress::base tinyxml2::tinyxml2)
meshpress_bench(diff_speed diff_speed.cc)
target_link_libraries(diff_speed PRIVATE meshpress::diff)
meshpress_bench(optimize_scale optimize_scale.cc)
target_link_libraries(optimize_scale PRIVATE meshpress_samples meshpress::optimize)
if(MESHOPTIMIZER_LIBRARY)
  meshpress_bench(optimize_compare optimize_compare.cc)
  target_link_libraries(optimize_compare PRIVATE meshpress::meshpress ${MESHOPTIMIZER_LIBRARY})
  # glb_error: decodes plain, meshopt- and Draco-compressed .glb (publish, gltfpack,
  # draco_transcoder) and measures each against its original with src/diff
  # (tools/bench/publish_size.sh).
  meshpress_bench(glb_error glb_error.cc)
  target_link_libraries(glb_error PRIVATE meshpress::meshpress meshpress::formats_web draco::draco
    nlohmann_json::nlohmann_json ${MESHOPTIMIZER_LIBRARY})
endif()
