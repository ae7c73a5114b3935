# SPDX-License-Identifier: Apache-2.0
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(seakeep_test_main STATIC main.cpp)
target_link_libraries(seakeep_test_main PUBLIC Catch2::Catch2)
# C++17 like the layers it is linked with: Catch2 compiles its std::string_view support only then, and
# a compiler whose default is older (clang 14: C++14) would otherwise leave those symbols undefined.
target_compile_features(seakeep_test_main PUBLIC cxx_std_17)
target_compile_definitions(seakeep_test_main PUBLIC
  SEAKEEP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  SEAKEEP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# seakeep_add_test_dir(<dir> <libs>...): tests/<dir>/test_*.cpp become one executable test_<dir>,
# each TEST_CASE registered with CTest.
# SEAKEEP_TEST_SPEC: a Catch2 test spec that picks the test cases CTest registers from every Catch2
# executable; empty registers all. The sanitizer CI run (scripts/ci_sanitize.sh) sets "~[heavy]~[.]"
# (a spec of exclusions alone would also pick the hidden [.] cases):
# the test cases tagged [heavy] take over 1.5 s each in release (the release suite's ctest times,
# 2-core machine, 2026-12-14) and 4-20 times that instrumented (docs/robustness.md).
set(SEAKEEP_TEST_SPEC "" CACHE STRING "Catch2 test spec of the test cases CTest registers (empty: all; e.g. ~[heavy])")
set(seakeep_test_spec)
if(SEAKEEP_TEST_SPEC)
  set(seakeep_test_spec TEST_SPEC "${SEAKEEP_TEST_SPEC}")
endif()

function(seakeep_add_test_dir dir)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(test_${dir} ${sources})
  # Never a unity build (the sanitize preset makes one of each library): the test files of a folder
  # each keep their own file-local helpers, often under the same names.
  set_target_properties(test_${dir} PROPERTIES UNITY_BUILD OFF)
  target_link_libraries(test_${dir} PRIVATE seakeep_test_main ${ARGN})
  seakeep_set_warnings(test_${dir})
  catch_discover_tests(test_${dir} ${seakeep_test_spec} TEST_PREFIX "${dir}: " PROPERTIES LABELS ${dir})
endfunction()

seakeep_add_test_dir(core seakeep::core)
seakeep_add_test_dir(geometry seakeep::geometry)
seakeep_add_test_dir(validation seakeep::geometry)
foreach(layer IN ITEMS waves green bem forces motion post io)
  if(TARGET seakeep::${layer})
    seakeep_add_test_dir(${layer} seakeep::${layer})
  endif()
endforeach()
# tests/validation/test_rao_frequency_domain.cpp runs the simulation and the frequency-domain
# coefficients (bem, motion, post, waves) beside the geometry-only validation tests.
if(TARGET test_validation AND TARGET seakeep::motion AND TARGET seakeep::post)
  target_link_libraries(test_validation PRIVATE seakeep::bem seakeep::motion seakeep::post seakeep::waves)
endif()
if(TARGET seakeep_cli)
  add_subdirectory(cli)
endif()
add_subdirectory(architecture)
add_subdirectory(docs)
add_subdirectory(package)
add_subdirectory(scripts)
