# SPDX-License-Identifier: GPL-3.0-or-later
# Browser tests of `meshpress publish` (label: browser):
#   browser_viewer          corpus meshes published and loaded in tools/viewer in Debian's
#                           headless Chromium; the scene must equal the publish report
#   browser_gltf_validator  the Khronos glTF validator on the same meshes, Draco and not
# They need node, /usr/bin/chromium and tools/viewer/node_modules (tools/install-deps.sh
# installs all three); without them they are not registered. Re-run cmake after installing.
find_program(MESHPRESS_NODE node)
set(MESHPRESS_CHROMIUM /usr/bin/chromium)
set(viewer_modules "${PROJECT_SOURCE_DIR}/tools/viewer/node_modules")

set(missing "")
if(NOT MESHPRESS_NODE)
  list(APPEND missing "node")
endif()
if(NOT EXISTS "${MESHPRESS_CHROMIUM}")
  list(APPEND missing "${MESHPRESS_CHROMIUM}")
endif()
foreach(package three playwright-core gltf-validator)
  if(NOT EXISTS "${viewer_modules}/${package}/package.json")
    list(APPEND missing "${viewer_modules}/${package}")
  endif()
endforeach()

if(missing)
  list(JOIN missing ", " missing_text)
  message(WARNING "browser tests not registered, missing: ${missing_text} "
                  "(tools/install-deps.sh installs them; then re-run cmake)")
  return()
endif()

# npm ci rewrites this file: a changed package set reconfigures.
if(EXISTS "${viewer_modules}/.package-lock.json")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
    "${viewer_modules}/.package-lock.json")
endif()

set(corpus "${MESHPRESS_CORPUS_DIR}/ogre")
set(if_corpus ${CMAKE_CURRENT_SOURCE_DIR}/../if_corpus.sh ${MESHPRESS_CORPUS_DIR})
add_test(NAME browser_viewer
  COMMAND ${if_corpus} ${MESHPRESS_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.mjs
    --meshpress $<TARGET_FILE:meshpress> --corpus ${corpus}
    --out ${CMAKE_CURRENT_BINARY_DIR}/viewer)
add_test(NAME browser_gltf_validator
  COMMAND ${if_corpus} ${MESHPRESS_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/validate.mjs
    --meshpress $<TARGET_FILE:meshpress> --corpus ${corpus}
    --out ${CMAKE_CURRENT_BINARY_DIR}/validator)
set_tests_properties(browser_viewer browser_gltf_validator PROPERTIES
  LABELS browser TIMEOUT 1800 COST 100 SKIP_RETURN_CODE 77)
