# SPDX-License-Identifier: Apache-2.0
# examples/consumer builds against seakeep both through find_package (after an install to a
# temporary prefix) and through add_subdirectory, with the same target names.
set(work ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME "package: find_package after install"
  COMMAND ${CMAKE_COMMAND} -DMODE=install -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
          -DWORK=${work}/install_mode -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
add_test(NAME "package: add_subdirectory"
  COMMAND ${CMAKE_COMMAND} -DMODE=subdirectory -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
          -DWORK=${work}/subdir_mode -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties("package: find_package after install" "package: add_subdirectory"
  PROPERTIES LABELS package TIMEOUT 900
  # Started first in a fresh build directory (no ctest timings yet): each compiles seakeep, 1-2 min,
  # and as the last tests to start they left one core idle at the end of the suite.
  COST 1000)
