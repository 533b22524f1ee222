# SPDX-License-Identifier: BSD-3-Clause
# A project outside the tree that uses an installed libsketch.
cmake_minimum_required(VERSION 3.22)
project(sketch_consumer CXX)
find_package(sketch 0.1 REQUIRED)
add_executable(sketch_consumer main.cpp)
target_link_libraries(sketch_consumer PRIVATE sketch::sketch)
