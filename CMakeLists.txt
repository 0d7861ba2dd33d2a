# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(meshpress VERSION 0.1.0 LANGUAGES CXX)

# A parent project may set our options as plain variables before add_subdirectory.
cmake_policy(SET CMP0077 NEW)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The build type is the parent's business when meshpress is a subproject.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MESHPRESS_WERROR "Treat warnings as errors" OFF)
option(MESHPRESS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MESHPRESS_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(MESHPRESS_TOOLS "Build the meshpress command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(MESHPRESS_TESTS "Build the tests (they need the tool)" ${PROJECT_IS_TOP_LEVEL})
option(MESHPRESS_BENCH "Build the benchmark helpers (tools/bench)" ${PROJECT_IS_TOP_LEVEL})
option(MESHPRESS_INSTALL "Install the libraries, headers, tool and package files"
  ${PROJECT_IS_TOP_LEVEL})
if(MESHPRESS_TESTS AND NOT MESHPRESS_TOOLS)
  message(FATAL_ERROR "MESHPRESS_TESTS needs MESHPRESS_TOOLS: the tests run the tool")
endif()

# CMAKE_INSTALL_LIBDIR also lays out the build tree (formats/: the web plug-in module).
include(GNUInstallDirs)
# The web plug-in module's folder, under the build tree and the install prefix alike.
set(meshpress_web_dir "${CMAKE_INSTALL_LIBDIR}/meshpress")
# What the module's loader and the module check that they share (formats/web_plugin.h).
set(meshpress_build_key
  "${PROJECT_VERSION}/${CMAKE_BUILD_TYPE}/sanitize=${MESHPRESS_SANITIZE}/fuzz=${MESHPRESS_FUZZ}")
include(cmake/warnings.cmake)
include(cmake/dependencies.cmake)
include(cmake/layers.cmake)

# The libraries, bottom up (meshpress_layer in cmake/layers.cmake). The pipeline layer
# (tools/pipeline) is a library too: it is added here, before tools/, whatever
# MESHPRESS_TOOLS says.
add_subdirectory(src)
add_subdirectory(formats)
add_subdirectory(tools/pipeline)
if(MESHPRESS_TOOLS OR MESHPRESS_FUZZ OR MESHPRESS_BENCH)
  add_subdirectory(tools)
endif()
# The sample meshes: for the README's quick start, the tests and the benchmarks.
if(PROJECT_IS_TOP_LEVEL OR MESHPRESS_TESTS OR MESHPRESS_BENCH)
  add_subdirectory(samples)
endif()
if(MESHPRESS_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MESHPRESS_INSTALL)
  include(cmake/install.cmake)
endif()
