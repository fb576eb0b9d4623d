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
add_subdirectory(src/eval)

# Optional SUMO backend (libsumo + netconvert, Debian package `sumo`). Without SUMO the
# rest of mtc builds unchanged and the `--engine sumo` paths report that it is missing.
option(MTC_WITH_SUMO "Build the SUMO backend if SUMO is installed" ON)
find_library(MTC_SUMOCPP_LIBRARY sumocpp)
find_path(MTC_SUMO_INCLUDE_DIR libsumo/libsumo.h)
find_program(MTC_NETCONVERT netconvert)
find_path(MTC_SUMO_HOME data/typemap PATHS /usr/share/sumo /usr/local/share/sumo $ENV{SUMO_HOME}
          NO_DEFAULT_PATH)
if(MTC_WITH_SUMO AND MTC_SUMOCPP_LIBRARY AND MTC_SUMO_INCLUDE_DIR AND MTC_NETCONVERT)
  set(MTC_HAVE_SUMO ON)
  if(NOT MTC_SUMO_HOME)
    set(MTC_SUMO_HOME "/usr/share/sumo")
  endif()
  message(STATUS "SUMO backend: ${MTC_SUMOCPP_LIBRARY}, ${MTC_NETCONVERT}")
  add_subdirectory(src/backends/sumo)
elseif(NOT MTC_WITH_SUMO)
  set(MTC_HAVE_SUMO OFF)
  message(STATUS "SUMO backend skipped: MTC_WITH_SUMO is OFF")
else()
  set(MTC_HAVE_SUMO OFF)
  message(STATUS "SUMO backend skipped: libsumocpp, libsumo/libsumo.h or netconvert not found "
                 "(install the Debian package 'sumo' to enable --engine sumo)")
endif()
add_subdirectory(bench)  # `mtc bench` runs the same google-benchmark cases
add_subdirectory(apps/mtc)
add_subdirectory(tools/probes)  # hand-written controllers: bounds on what control can gain

if(MTC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Optional Python API (python/, docs/python.md): a pybind11 module over the environments.
# scripts/python-env.sh makes a virtual environment with pybind11 and the test packages and
# passes its interpreter as Python_EXECUTABLE; without Python's headers or pybind11 the rest
# of mtc builds unchanged.
option(MTC_WITH_PYTHON "Build the Python module if Python and pybind11 are found" ON)
set(MTC_HAVE_PYTHON OFF)
if(MTC_WITH_PYTHON)
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir
                    OUTPUT_VARIABLE MTC_PYBIND11_DIR OUTPUT_STRIP_TRAILING_WHITESPACE
                    RESULT_VARIABLE MTC_PYBIND11_RC ERROR_QUIET)
    if(MTC_PYBIND11_RC EQUAL 0)
      set(PYBIND11_FINDPYTHON ON)  # the interpreter found above, not a second search
      find_package(pybind11 CONFIG QUIET HINTS ${MTC_PYBIND11_DIR})
    endif()
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    set(MTC_HAVE_PYTHON ON)
    message(STATUS "Python module: ${Python_EXECUTABLE} (${Python_VERSION}), pybind11 ${pybind11_VERSION}")
    add_subdirectory(python)
  else()
    message(STATUS "Python module skipped: no Python ${Python_VERSION} headers or no pybind11 "
                   "for ${Python_EXECUTABLE} (bash scripts/python-env.sh sets them up)")
  endif()
else()
  message(STATUS "Python module skipped: MTC_WITH_PYTHON is OFF")
endif()
