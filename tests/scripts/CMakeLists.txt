# SPDX-License-Identifier: Apache-2.0
# Tests of the plotting scripts (scripts/*.py) with the system Python, whose numpy and matplotlib come
# from Debian (python3-matplotlib, installed by scripts/setup.sh). Without them the tests are left out
# with a notice, and nothing else changes.
if(EXISTS /usr/bin/python3)
  set(seakeep_python /usr/bin/python3)
else()
  find_package(Python3 COMPONENTS Interpreter QUIET)
  set(seakeep_python ${Python3_EXECUTABLE})
endif()
if(seakeep_python)
  execute_process(COMMAND ${seakeep_python} -c "import numpy, matplotlib" RESULT_VARIABLE seakeep_python_plots
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(seakeep_python AND seakeep_python_plots EQUAL 0)
  foreach(script IN ITEMS plot_responses plot_motions)
    add_test(NAME "scripts: ${script}" COMMAND ${seakeep_python} ${CMAKE_CURRENT_SOURCE_DIR}/test_${script}.py)
    set_tests_properties("scripts: ${script}" PROPERTIES LABELS scripts)
  endforeach()
  # scripts/paper_case.sh runs `seakeep run` at several levels and plots them (a tiny mesh: ~10 s).
  if(TARGET seakeep_cli)
    add_test(NAME "scripts: paper_case" COMMAND ${seakeep_python} ${CMAKE_CURRENT_SOURCE_DIR}/test_paper_case.py
             $<TARGET_FILE:seakeep_cli>)
    set_tests_properties("scripts: paper_case" PROPERTIES LABELS scripts)
  endif()
else()
  message(STATUS "seakeep: no Python with numpy and matplotlib: the plotting-script tests are left out")
endif()
