cmake_minimum_required(VERSION 3.25)
project(limbmpc VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LIMBMPC_BUILD_TESTS "Build the ctest suite" ON)
option(LIMBMPC_BUILD_BENCHMARKS "Build the benchmark programs (bench/)" ON)
option(LIMBMPC_BUILD_STUDY "Build the hold-study programs (study/)" ON)
option(LIMBMPC_BUILD_PYTHON "Build the Python module (import limbmpc; needs pybind11-dev, python3-dev)" ON)
set(LIMBMPC_PYTHON /usr/bin/python3 CACHE FILEPATH "The Python the module is built for and tested with")
set(LIMBMPC_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where cmake --install puts the Python package (relative to the prefix)")
option(LIMBMPC_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; scripts/fuzz.sh)" OFF)
option(LIMBMPC_SANITIZE "Build everything with ASan and UBSan (scripts/sanitize.sh)" OFF)
# Build speed (results/bench/build.md): each target's sources compiled in
# batches, and ccache when present. Precompiled headers are an option, off:
# measured, they saved nothing (the optimiser, not parsing, takes the time)
# and their own compiles cost more than that.
option(LIMBMPC_UNITY_BUILD "Compile each target's sources in batches (CMAKE_UNITY_BUILD)" ON)
option(LIMBMPC_PCH "Precompile the heavy third-party headers (Eigen, MuJoCo, yaml-cpp, nlohmann-json, GoogleTest)" OFF)
if(LIMBMPC_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8 CACHE STRING "Sources per unity batch")
endif()
find_program(LIMBMPC_CCACHE ccache)
if(LIMBMPC_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # pch_defines,time_macros: what ccache needs to cache sources built with a
  # precompiled header.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros ${LIMBMPC_CCACHE})
endif()

if(LIMBMPC_SANITIZE)
  # Our code and the header-only Eigen are instrumented; Debian's libraries
  # are not. _GLIBCXX_ASSERTIONS adds libstdc++'s bounds checks on top.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -D_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined)
endif()

if(LIMBMPC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LIMBMPC_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Everything compiled here gets ASan, UBSan and libFuzzer's coverage, the
  # header-only Eigen and nlohmann::json included. yaml-cpp, MuJoCo, NLopt and
  # the C++ runtime are Debian's gcc-built libraries, linked as they are:
  # bugs inside them are seen only where they corrupt our memory.
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian bookworm package found through its own CMake config.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(mujoco 2.2 REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)
add_library(EGL::EGL ALIAS OpenGL::EGL)
# limbmpc view's window. Optional: the reproduction and the studies do not
# open windows (scripts/reproduce.sh does not install it); without it
# `limbmpc view` says what to install.
find_package(glfw3 3.3 QUIET)
if(NOT glfw3_FOUND)
  message(STATUS "limbmpc: GLFW not found: limbmpc view is not built in (Debian: apt-get install libglfw3-dev)")
endif()
# Debian ships NLopt's C and C++ configs under one package name; take the C++ one.
if(NOT NLopt_DIR AND EXISTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx/NLoptConfig.cmake)
  set(NLopt_DIR /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)
endif()
find_package(NLopt 2.7 REQUIRED)
if(NOT TARGET NLopt::nlopt_cxx)
  message(FATAL_ERROR "NLopt's C++ library (libnlopt-cxx-dev) was not found")
endif()

add_library(limbmpc_warnings INTERFACE)
target_compile_options(limbmpc_warnings INTERFACE -Wall -Wextra -Wpedantic)

# Provenance compiled into the binary: version, git commit and dirty flag,
# refreshed on every build.
set(LIMBMPC_GENERATED ${CMAKE_BINARY_DIR}/generated)
add_custom_target(limbmpc_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${LIMBMPC_GENERATED}/common/version.hpp -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${LIMBMPC_GENERATED}/common/version.hpp)

# Precompiled headers: the heavy third-party headers, parsed once for the
# libraries and programs (limbmpc_pch) and once with GoogleTest on top for the
# tests (limbmpc_pch_tests); every target reuses one of the two. All targets
# share the same compile flags, which reusing a precompiled header needs.
# <iostream> is left out: it adds a static initialiser to every source.
set(LIMBMPC_PCH_HEADERS
  <algorithm> <array> <chrono> <cmath> <filesystem> <functional> <map> <memory> <optional>
  <set> <sstream> <stdexcept> <string> <vector>
  <Eigen/Core> <Eigen/Cholesky> <Eigen/LU> <Eigen/QR>
  <mujoco/mujoco.h> <yaml-cpp/yaml.h> <nlohmann/json.hpp>)
function(limbmpc_pch_target name)
  cmake_parse_arguments(ARG "" "" "HEADERS;DEPS" ${ARGN})
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/pch/${name}.cpp CONTENT "// ${name}: the precompiled header's own source\n")
  add_library(${name} OBJECT ${CMAKE_BINARY_DIR}/pch/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} limbmpc_warnings)
  target_precompile_headers(${name} PRIVATE ${ARG_HEADERS})
  set_target_properties(${name} PROPERTIES UNITY_BUILD OFF)
endfunction()
# limbmpc_reuse_pch(TARGET [TESTS]): TARGET's sources get limbmpc_pch (or limbmpc_pch_tests).
function(limbmpc_reuse_pch target)
  if(NOT LIMBMPC_PCH)
    return()
  endif()
  if("${ARGN}" STREQUAL "TESTS")
    target_precompile_headers(${target} REUSE_FROM limbmpc_pch_tests)
  else()
    target_precompile_headers(${target} REUSE_FROM limbmpc_pch)
  endif()
endfunction()
if(LIMBMPC_PCH)
  limbmpc_pch_target(limbmpc_pch HEADERS ${LIMBMPC_PCH_HEADERS}
                     DEPS Eigen3::Eigen mujoco::mujoco yaml-cpp nlohmann_json::nlohmann_json)
endif()

add_subdirectory(src)

set(LIMBMPC_PYTHON_BUILT OFF)
if(LIMBMPC_BUILD_PYTHON AND NOT LIMBMPC_FUZZ AND NOT LIMBMPC_SANITIZE)
  add_subdirectory(python)
endif()

if(LIMBMPC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  if(LIMBMPC_PCH)
    limbmpc_pch_target(limbmpc_pch_tests HEADERS ${LIMBMPC_PCH_HEADERS} <gtest/gtest.h>
                       DEPS Eigen3::Eigen mujoco::mujoco yaml-cpp nlohmann_json::nlohmann_json GTest::gtest)
  endif()
  add_subdirectory(tests)
endif()

# Fuzz targets: libFuzzer binaries under LIMBMPC_FUZZ, the corpus replay under ctest.
if(LIMBMPC_BUILD_TESTS OR LIMBMPC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(LIMBMPC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(LIMBMPC_BUILD_STUDY)
  add_subdirectory(study)
endif()
