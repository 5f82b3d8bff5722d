# Runs the include check of one library part (cmake/check_part_includes.cmake,
# dsn~library-parts~1) on a probe file that includes one header, and checks the outcome
# (tests/build/CMakeLists.txt).
#   -DRULES=file               the part's rules, written by the configure step
#   -DCHECK=file               cmake/check_part_includes.cmake
#   -DKIND=SOURCES|HEADERS     the probe stands for a source or a header of the part
#   -DINCLUDE=name             what the probe includes, e.g. andi/linalg/lyapunov.hpp or ../x.hpp
#   -DEXPECT=refused|allowed
#   -DWORK=dir                 where the probe is written
cmake_minimum_required(VERSION 3.25)
include(${RULES})
set(probe ${WORK}/probe.txt)
file(WRITE ${probe} "// probe of dsn~library-parts~1 for the part ${PART}\n#include \"${INCLUDE}\"\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DRULES=${RULES} -D${KIND}=${probe} -P ${CHECK}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(EXPECT STREQUAL "refused")
  if(rc EQUAL 0)
    message(FATAL_ERROR "the check let the part ${PART} include ${INCLUDE} (${KIND}), which it must refuse")
  endif()
  string(FIND "${all}" "the part ${PART} includes what it may not" at_message)
  string(FIND "${all}" "${INCLUDE}" at_include)
  if(at_message EQUAL -1 OR at_include EQUAL -1)
    message(FATAL_ERROR "the check failed, but not with its message naming ${INCLUDE} (exit ${rc}):\n${all}")
  endif()
elseif(EXPECT STREQUAL "allowed")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the check refused ${INCLUDE} (${KIND}) in the part ${PART} (exit ${rc}):\n${all}")
  endif()
else()
  message(FATAL_ERROR "EXPECT must be refused or allowed, got '${EXPECT}'")
endif()
message(STATUS "as expected (${EXPECT}): ${PART}, ${KIND}, ${INCLUDE}\n${all}")
