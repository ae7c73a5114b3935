# SPDX-License-Identifier: Apache-2.0
# CLI tests: Catch2 tests of the command functions (tests/cli/test_*.cpp) and end-to-end runs of the
# seakeep executable that check its stable output contract.
file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
if(sources)
  add_executable(test_cli ${sources})
  set_target_properties(test_cli PROPERTIES UNITY_BUILD OFF)  # file-local helpers share names (tests/CMakeLists.txt)
  target_link_libraries(test_cli PRIVATE seakeep_test_main seakeep_cli_commands)
  target_compile_definitions(test_cli PRIVATE SEAKEEP_CLI_EXE="$<TARGET_FILE:seakeep_cli>")
  # test_determinism.cpp sets the OpenMP thread count in process.
  find_package(OpenMP REQUIRED)
  target_link_libraries(test_cli PRIVATE OpenMP::OpenMP_CXX)
  # The mpirun test of `seakeep sweep` (1, 2, 4 ranks), only when seakeep is built with MPI.
  if(SEAKEEP_SWEEP_MPI)
    target_compile_definitions(test_cli PRIVATE SEAKEEP_TEST_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
  seakeep_set_warnings(test_cli)
  catch_discover_tests(test_cli ${seakeep_test_spec} TEST_PREFIX "cli: " PROPERTIES LABELS cli)
endif()
