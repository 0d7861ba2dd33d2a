# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets (configure with CXX=clang++ -DMESHPRESS_FUZZ=ON). Run by tools/check.sh.
function(meshpress_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE meshpress::formats meshpress::warnings
    meshpress::sanitize)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

meshpress_fuzzer(fuzz_ogre_binary fuzz_ogre_binary.cc)
meshpress_fuzzer(fuzz_ogre_xml fuzz_ogre_xml.cc)
meshpress_fuzzer(fuzz_ogre_skeleton fuzz_ogre_skeleton.cc)
meshpress_fuzzer(fuzz_max3ds fuzz_max3ds.cc)
meshpress_fuzzer(fuzz_ogre_material fuzz_ogre_material.cc)
meshpress_fuzzer(fuzz_web fuzz_web.cc)
target_link_libraries(fuzz_web PRIVATE meshpress::formats_web)
meshpress_fuzzer(fuzz_image fuzz_image.cc)
target_link_libraries(fuzz_image PRIVATE meshpress::formats_web)
