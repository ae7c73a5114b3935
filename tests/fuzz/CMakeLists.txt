# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets, one per parser (SEAKEEP_FUZZ=ON, clang; the top-level CMakeLists.txt adds the
# coverage and sanitizer flags to every target). Run them with scripts/ci_fuzz.sh; seeds are the
# real files of data/, examples/cases/ and tests/data/ plus tests/fuzz/seeds/.
set(cli_dir ${PROJECT_SOURCE_DIR}/lib/cli)
set(fuzz_targets fuzz_gdf fuzz_stl fuzz_nemoh fuzz_offsets fuzz_case fuzz_green_eval)

function(seakeep_add_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${cli_dir})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

seakeep_add_fuzzer(fuzz_gdf)
seakeep_add_fuzzer(fuzz_stl)
seakeep_add_fuzzer(fuzz_nemoh)
target_link_libraries(fuzz_gdf PRIVATE seakeep::geometry)
target_link_libraries(fuzz_stl PRIVATE seakeep::geometry)
target_link_libraries(fuzz_nemoh PRIVATE seakeep::geometry)
# The CLI's HULL parsing and green-eval, compiled in directly (the CLI library would pull in every
# layer above geometry).
seakeep_add_fuzzer(fuzz_offsets ${cli_dir}/hull_input.cpp)
target_link_libraries(fuzz_offsets PRIVATE seakeep::geometry)
seakeep_add_fuzzer(fuzz_green_eval ${cli_dir}/green_eval.cpp)
target_link_libraries(fuzz_green_eval PRIVATE seakeep::green)
if(TARGET seakeep::io)
  seakeep_add_fuzzer(fuzz_case)
  target_link_libraries(fuzz_case PRIVATE seakeep::io)
else()
  list(REMOVE_ITEM fuzz_targets fuzz_case)
endif()
add_custom_target(fuzzers DEPENDS ${fuzz_targets})
