# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(meshpress VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(MESHPRESS_WERROR "Treat warnings as errors" OFF)
option(MESHPRESS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MESHPRESS_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(MESHPRESS_TESTS "Build the tests" ON)
option(MESHPRESS_BENCH "Build the benchmark helpers (tools/bench)" ON)

# Warnings for our own targets (third-party headers are included as SYSTEM).
add_library(meshpress_warnings INTERFACE)
target_compile_options(meshpress_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${MESHPRESS_WERROR}>:-Werror>)

if(MESHPRESS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MESHPRESS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(CLI11 REQUIRED)

add_subdirectory(src)
add_subdirectory(formats)
add_subdirectory(tools)
add_subdirectory(samples)
if(MESHPRESS_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
