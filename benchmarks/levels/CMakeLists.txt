# SPDX-License-Identifier: Apache-2.0
# Whole-run level-1/3 driver with a memory length T_mem (never run by CTest): run_levels.sh -m uses it.
add_executable(level3_memory_length level3_memory_length.cpp)
target_link_libraries(level3_memory_length PRIVATE seakeep::motion seakeep::post)
