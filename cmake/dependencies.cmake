# SPDX-License-Identifier: GPL-3.0-or-later
# Every third-party package meshpress uses, found once, with who uses it. tools/install-deps.sh
# is the Debian package list that provides them. A subproject build finds only what the
# enabled parts need.

find_package(Threads REQUIRED)  # base (src/base/parallel.h)

# optimize (src/merge/triangulate.cc only): CGAL, header-only, on GMP and MPFR. Its exact
# number types leave references to GMP's mpn functions in the object (none to MPFR), so
# the installed static library needs GMP at link time; CGAL::CGAL names it by absolute path,
# the installed package through pkg-config (cmake/meshpressConfig.cmake.in, meshpress.pc.in).
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MESHPRESS_GMP REQUIRED IMPORTED_TARGET gmp)

# formats: the Ogre XML plug-in (tinyxml2, fast_float), the web plug-ins (Draco, whose glTF
# headers include Eigen; nlohmann_json in formats/gltf).
find_package(tinyxml2 REQUIRED)
find_package(FastFloat REQUIRED)
find_package(draco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
# formats/image, the glTF publisher's textures: stb_image decodes PNG, JPEG, TGA and BMP (its
# header only, compiled into formats/image/stb_decode.cc; Debian's libstb.so is not linked
# there), libsquish decodes the DDS blocks, libpng encodes PNG, zlib's crc32 checks the PNG
# files passed through. Debian's libsquish.pc has an empty prefix (-I/include, which CMake
# refuses in an imported target), so libsquish is found by hand as Squish::Squish, as
# cmake/meshpressConfig.cmake.in finds it for the installed package.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_library(MESHPRESS_SQUISH_LIBRARY squish REQUIRED)
find_path(MESHPRESS_SQUISH_INCLUDE_DIR squish.h REQUIRED)
if(NOT TARGET Squish::Squish)
  add_library(Squish::Squish UNKNOWN IMPORTED)
  set_target_properties(Squish::Squish PROPERTIES IMPORTED_LOCATION "${MESHPRESS_SQUISH_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${MESHPRESS_SQUISH_INCLUDE_DIR}")
endif()

# The tool (CLI11; stb, found above, writes the diff image), also used by the tests.
if(MESHPRESS_TOOLS)
  find_package(CLI11 REQUIRED)
endif()

if(MESHPRESS_TESTS)
  find_package(GTest REQUIRED)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)  # tools/check_includes.py
  # .3ds: lib3ds (Debian's lib3ds-dev) only as a test oracle, in its own process.
  find_library(LIB3DS_LIBRARY NAMES 3ds)
  find_path(LIB3DS_INCLUDE_DIR lib3ds/file.h)
endif()

if(MESHPRESS_BENCH)
  # Optional: the comparisons with meshoptimizer (tools/install-deps.sh --bench).
  find_library(MESHOPTIMIZER_LIBRARY meshoptimizer)
endif()
