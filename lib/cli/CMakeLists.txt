# SPDX-License-Identifier: Apache-2.0
# The reference command-line driver. Commands live in lib/cli/*.cpp (built into a library that the
# CLI tests link); main.cpp only wires them into CLI11.
find_package(CLI11 REQUIRED)
file(GLOB command_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(REMOVE_ITEM command_sources "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp")
# `seakeep run` needs the motion layer (and post, io); it is left out while that layer is absent.
set(SEAKEEP_CLI_HAS_RUN OFF)
if(TARGET seakeep::motion AND TARGET seakeep::post AND TARGET seakeep::io)
  set(SEAKEEP_CLI_HAS_RUN ON)
else()
  list(REMOVE_ITEM command_sources "${CMAKE_CURRENT_SOURCE_DIR}/run_case.cpp")
endif()
add_library(seakeep_cli_commands STATIC ${command_sources})
target_include_directories(seakeep_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seakeep_cli_commands PUBLIC seakeep::bem seakeep::geometry seakeep::io CLI11::CLI11)
if(SEAKEEP_CLI_HAS_RUN)
  target_link_libraries(seakeep_cli_commands PUBLIC seakeep::motion seakeep::post seakeep::io)
  target_compile_definitions(seakeep_cli_commands PUBLIC SEAKEEP_CLI_HAS_RUN=1)
endif()
target_compile_definitions(seakeep_cli_commands PRIVATE
  SEAKEEP_INSTALLED_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/seakeep"
  SEAKEEP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
seakeep_set_warnings(seakeep_cli_commands)
add_executable(seakeep_cli main.cpp)
set_target_properties(seakeep_cli PROPERTIES OUTPUT_NAME seakeep RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(seakeep_cli PRIVATE seakeep_cli_commands)
seakeep_set_warnings(seakeep_cli)
