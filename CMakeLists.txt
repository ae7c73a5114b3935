# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(seakeep VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "3-D time-domain seakeeping with a transient free-surface Green function")

# fmt's pattern: developer options default on only when seakeep is the top-level project.
set(SEAKEEP_IS_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(SEAKEEP_BUILD_TESTS "Build the Catch2 test suite" ${SEAKEEP_IS_TOP_LEVEL})
option(SEAKEEP_BUILD_EXAMPLES "Build the example drivers" ${SEAKEEP_IS_TOP_LEVEL})
option(SEAKEEP_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" OFF)
option(SEAKEEP_BUILD_CLI "Build the seakeep command-line driver" ON)
option(SEAKEEP_INSTALL "Generate the install target and package config" ${SEAKEEP_IS_TOP_LEVEL})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(SeakeepDependencies)
include(SeakeepWarnings)
include(SeakeepLayer)

# libFuzzer targets for the file parsers (tests/fuzz, docs/robustness.md), in their own build
# directory: every library is built with coverage instrumentation, ASan and UBSan (clang only; the
# build type's flags give the debug information, -g1 in scripts/ci_fuzz.sh and scripts/ci_sanitize.sh).
option(SEAKEEP_FUZZ "Build the libFuzzer parser targets in tests/fuzz (clang only)" OFF)
if(SEAKEEP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SEAKEEP_FUZZ=ON needs clang's libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Layers, bottom to top; each links only to the layers below it (ARCHITECTURE.md).
add_subdirectory(lib/core)
add_subdirectory(lib/geometry)
foreach(layer IN ITEMS waves green bem forces motion post io)
  if(EXISTS "${PROJECT_SOURCE_DIR}/lib/${layer}/CMakeLists.txt")
    add_subdirectory(lib/${layer})
  endif()
endforeach()
if(SEAKEEP_BUILD_CLI AND EXISTS "${PROJECT_SOURCE_DIR}/lib/cli/CMakeLists.txt")
  add_subdirectory(lib/cli)
endif()

if(SEAKEEP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SEAKEEP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SEAKEEP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SEAKEEP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(SEAKEEP_INSTALL)
  include(SeakeepInstall)
endif()

# API documentation: `cmake --build <dir> --target docs` runs Doxygen on the public headers and
# docs/*.md into <dir>/docs/html when Doxygen is found (top level only); without Doxygen there is
# no docs target and nothing else changes.
if(SEAKEEP_IS_TOP_LEVEL)
  find_package(Doxygen QUIET)
  if(DOXYGEN_FOUND)
    configure_file(${PROJECT_SOURCE_DIR}/docs/Doxyfile.in ${PROJECT_BINARY_DIR}/Doxyfile @ONLY)
    add_custom_target(docs
      COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/docs
      COMMAND Doxygen::doxygen ${PROJECT_BINARY_DIR}/Doxyfile
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      COMMENT "API documentation with Doxygen: ${PROJECT_BINARY_DIR}/docs/html/index.html"
      VERBATIM)
  endif()
endif()
