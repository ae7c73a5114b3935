# SPDX-License-Identifier: Apache-2.0
# cmake -DDOXYGEN=<doxygen> -DINPUT=<include/seakeep> -DWORK=<dir> -P check_briefs.cmake
# Runs Doxygen over the public headers with WARN_IF_UNDOCUMENTED (issue 7: "Doxygen-style briefs on
# every public declaration") and fails, listing them, if any class, function, member, typedef, enum
# or variable has no brief. Overrides inherit the base class's brief (INHERIT_DOCS, Doxygen's default);
# namespace detail is not public API and is excluded, as in docs/Doxyfile.in.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(WRITE "${WORK}/Doxyfile" "OUTPUT_DIRECTORY = ${WORK}/out
INPUT = ${INPUT}
FILE_PATTERNS = *.hpp
RECURSIVE = YES
EXTRACT_ALL = NO
EXTRACT_STATIC = YES
EXCLUDE_SYMBOLS = detail detail::*
BUILTIN_STL_SUPPORT = YES
GENERATE_HTML = NO
GENERATE_LATEX = NO
QUIET = YES
WARN_IF_UNDOCUMENTED = YES
WARN_IF_DOC_ERROR = YES
WARN_NO_PARAMDOC = NO
WARN_LOGFILE = ${WORK}/warnings.txt
")
execute_process(COMMAND "${DOXYGEN}" "${WORK}/Doxyfile" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "doxygen failed (${rc}):\n${out}\n${err}")
endif()
file(STRINGS "${WORK}/warnings.txt" warnings REGEX "warning:")
list(LENGTH warnings n)
if(n GREATER 0)
  list(REMOVE_DUPLICATES warnings)
  list(LENGTH warnings n)
  string(REPLACE ";" "\n" text "${warnings}")
  message(FATAL_ERROR "${n} public declarations in ${INPUT} lack a Doxygen brief (/// above or ///< beside):\n${text}")
endif()
message(STATUS "every public declaration in ${INPUT} has a Doxygen brief")
