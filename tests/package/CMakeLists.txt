# SPDX-License-Identifier: GPL-3.0-or-later
# A project of its own that uses an installed meshpress (tests/package/run.sh builds it).
cmake_minimum_required(VERSION 3.25)
project(meshpress_consumer LANGUAGES CXX)
find_package(meshpress 0.1 REQUIRED)
add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE meshpress::meshpress)
