# SPDX-License-Identifier: Apache-2.0
# Microbenchmarks (Google Benchmark) and whole-run timings; never part of CTest.
find_package(benchmark REQUIRED)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/green/CMakeLists.txt" AND TARGET seakeep::green)
  add_subdirectory(green)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bem/CMakeLists.txt" AND TARGET seakeep::bem)
  add_subdirectory(bem)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/levels/CMakeLists.txt" AND TARGET seakeep::motion AND TARGET seakeep::post)
  add_subdirectory(levels)
endif()
