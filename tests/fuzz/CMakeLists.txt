# libFuzzer targets for what mtc reads from users and disks: run configs (+ --set) and
# checkpoint files (docs/reliability.md, "Fuzzing and sanitizers"). A project of its own,
# because libFuzzer needs clang and the rest of mtc is built with g++: the main build adds it
# with ExternalProject (tests/CMakeLists.txt, MTC_FUZZ) and ctest runs it for a bounded time
# (run_fuzzer.sh). Only the parsing code is compiled here, with coverage, ASan and UBSan; the
# system libraries it calls (yaml-cpp, fmt) are Debian's g++ builds, uninstrumented.
cmake_minimum_required(VERSION 3.25)
project(mtc_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
endif()

set(MTC_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)

# UBSan findings abort (not only print), so the fuzzer stops and keeps the input.
set(MTC_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# The config and checkpoint-header code exactly as mtc compiles it, instrumented for coverage.
add_library(mtc_parsers STATIC
  ${MTC_ROOT}/src/io/config.cpp
  ${MTC_ROOT}/src/env/config.cpp
  ${MTC_ROOT}/src/env/env_spec.cpp
  ${MTC_ROOT}/src/scenarios/registry.cpp
  ${MTC_ROOT}/src/rl/train_config.cpp
  ${MTC_ROOT}/src/rl/run_flags.cpp
  ${MTC_ROOT}/src/rl/checkpoint_file.cpp)
target_include_directories(mtc_parsers PUBLIC ${MTC_ROOT}/src)
target_compile_options(mtc_parsers PUBLIC -g -O1 ${MTC_SANITIZE} -fsanitize=fuzzer-no-link
                                          -Wall -Wextra)
target_compile_definitions(mtc_parsers PRIVATE MTC_CONFIG_DIR="${MTC_ROOT}/configs")
target_link_libraries(mtc_parsers PUBLIC fmt::fmt nlohmann_json::nlohmann_json yaml-cpp)
target_link_options(mtc_parsers PUBLIC ${MTC_SANITIZE})

foreach(target config_fuzz checkpoint_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE mtc_parsers)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# libtorch's archive loader (torch_archive_fuzz.cpp says why it is separate): built on request,
# run by hand (docs/reliability.md), never by ctest. Seed: the payload of a real checkpoint.
option(MTC_FUZZ_TORCH "Build the libtorch archive fuzzer (slow to compile; not run by ctest)" OFF)
if(MTC_FUZZ_TORCH)
  add_executable(torch_archive_fuzz torch_archive_fuzz.cpp)
  set_target_properties(torch_archive_fuzz PROPERTIES CXX_STANDARD 17)  # libtorch 1.13 + clang
  target_include_directories(torch_archive_fuzz SYSTEM PRIVATE /usr/include/torch/csrc/api/include)
  target_compile_options(torch_archive_fuzz PRIVATE -g -O1 ${MTC_SANITIZE})
  target_link_options(torch_archive_fuzz PRIVATE ${MTC_SANITIZE} -fsanitize=fuzzer)
  target_link_libraries(torch_archive_fuzz PRIVATE torch torch_cpu c10)
endif()
