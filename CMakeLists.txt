cmake_minimum_required(VERSION 3.25)
project(mtc VERSION 0.1.0 LANGUAGES CXX)

# Mixed Traffic Control and Coordination from Pixels, in C++.
# Layers are separate libraries (see docs/architecture.md); the core (sim, scenarios)
# needs nothing but the standard library.

option(MTC_BUILD_TESTS "Build the gtest suite" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Flags live on an interface target, never globally. -ffp-contract=off keeps results
# bit-identical whether or not the compiler would fuse multiply-adds; no fast-math.
add_library(mtc_options INTERFACE)
target_compile_options(mtc_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -ffp-contract=off)
target_include_directories(mtc_options INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)

find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(CGIF REQUIRED IMPORTED_TARGET cgif)
# libtorch (Debian's libtorch-dev) for the trainer; its dense layers run on OpenBLAS
# (libopenblas0-openmp), its convolutions on oneDNN.
find_package(Torch REQUIRED)

add_subdirectory(src/sim)
add_subdirectory(src/scenarios)
add_subdirectory(src/render)
add_subdirectory(src/env)
add_subdirectory(src/io)
add_subdirectory(src/rl)
add_subdirectory(bench)  # `mtc bench` runs the same google-benchmark cases
add_subdirectory(apps/mtc)

if(MTC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
