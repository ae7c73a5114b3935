# SPDX-License-Identifier: Apache-2.0
# Numbered example drivers (beginner → advanced); each is built in CI and run by a CTest smoke test.
# Drivers numbered 300 and above use the simulation layers (forces, motion, post) and are built
# when those layers are.
# The top level calls enable_testing() after this directory is added; without this call here the
# smoke tests below would not reach CTest.
if(SEAKEEP_BUILD_TESTS)
  enable_testing()
endif()
file(GLOB example_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9][0-9]_*.cpp")
set(SEAKEEP_EXAMPLES_HAVE_MOTION OFF)
if(TARGET seakeep::motion AND TARGET seakeep::post)
  set(SEAKEEP_EXAMPLES_HAVE_MOTION ON)
endif()
foreach(src IN LISTS example_sources)
  get_filename_component(name ${src} NAME_WE)
  string(SUBSTRING ${name} 0 3 number)
  if(number GREATER_EQUAL 300 AND NOT SEAKEEP_EXAMPLES_HAVE_MOTION)
    continue()
  endif()
  add_executable(example_${name} ${src})
  target_link_libraries(example_${name} PRIVATE seakeep::bem seakeep::geometry)
  if(number GREATER_EQUAL 300)
    target_link_libraries(example_${name} PRIVATE seakeep::motion seakeep::post)
  endif()
  target_compile_definitions(example_${name} PRIVATE SEAKEEP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  seakeep_set_warnings(example_${name})
  if(SEAKEEP_BUILD_TESTS)
    add_test(NAME "example: ${name}" COMMAND example_${name} --smoke
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties("example: ${name}" PROPERTIES LABELS example TIMEOUT 120)
  endif()
endforeach()
