# SPDX-License-Identifier: Apache-2.0
# cmake -DMODE=install|subdirectory -DSOURCE=.. -DBUILD=.. -DWORK=.. -P run_consumer.cmake
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
file(REMOVE_RECURSE "${WORK}")
if(MODE STREQUAL "install")
  run(${CMAKE_COMMAND} --install "${BUILD}" --prefix "${WORK}/prefix")
  run(${CMAKE_COMMAND} -S "${SOURCE}/examples/consumer" -B "${WORK}/build" -G "${GENERATOR}"
      -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${WORK}/prefix")
else()
  run(${CMAKE_COMMAND} -S "${SOURCE}/examples/consumer" -B "${WORK}/build" -G "${GENERATOR}"
      -DCMAKE_BUILD_TYPE=Release "-DSEAKEEP_SOURCE_DIR=${SOURCE}"
      # One translation unit a library: the test is of the build and link through add_subdirectory, and
      # this halves its compile time (127 s of CPU against 64 s, 2026-12-14).
      -DCMAKE_UNITY_BUILD=ON)
endif()
run(${CMAKE_COMMAND} --build "${WORK}/build" -j2)
run("${WORK}/build/consumer")
if(NOT last_output MATCHES "wigley volume")
  message(FATAL_ERROR "consumer printed no result:\n${last_output}")
endif()
message(STATUS "${last_output}")
