# Runs `andi conform` on copies of two vector files (fig3, eq74) against a results folder that
# another implementation might have written, with one fault (issue 20, findings 4-6).
#   -DANDI=path            the andi executable
#   -DGOLDEN=dir           golden/vectors
#   -DOUT=dir              a scratch folder (emptied)
#   -DMODE=missing|nan|infinity|item
#       missing: no results file for eq74 (fig3's is an exact copy);
#       nan, infinity: fig3's vector 3 has its yaw_rad written as Python's json.dump writes a
#       non-finite float (NaN, -Infinity);
#       item: fig3's results file is labelled "eq10"
#   -DEXPECT_EXIT=N, -DEXPECT_REGEX=re   as run_and_expect.cmake
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}/vectors" "${OUT}/results")
file(READ "${GOLDEN}/fig3.json" fig3)
file(READ "${GOLDEN}/eq74.json" eq74)
file(WRITE "${OUT}/vectors/fig3.json" "${fig3}")
file(WRITE "${OUT}/vectors/eq74.json" "${eq74}")
set(results "${fig3}")
if(NOT MODE STREQUAL "missing")
  file(WRITE "${OUT}/results/eq74.json" "${eq74}")
endif()
if(MODE STREQUAL "nan" OR MODE STREQUAL "infinity")
  # A placeholder number first (CMake's JSON cannot hold the token), then the token itself.
  string(JSON results SET "${results}" vectors 3 output yaw_rad "123456789.25")
  if(MODE STREQUAL "nan")
    string(REPLACE "123456789.25" "NaN" results "${results}")
  else()
    string(REPLACE "123456789.25" "-Infinity" results "${results}")
  endif()
elseif(MODE STREQUAL "item")
  string(JSON results SET "${results}" item "\"eq10\"")
elseif(NOT MODE STREQUAL "missing")
  message(FATAL_ERROR "unknown MODE '${MODE}'")
endif()
file(WRITE "${OUT}/results/fig3.json" "${results}")
execute_process(COMMAND "${ANDI}" conform "${OUT}/vectors" --results "${OUT}/results"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(NOT "${rc}" STREQUAL "${EXPECT_EXIT}")
  message(FATAL_ERROR "expected exit code ${EXPECT_EXIT}, got ${rc}\n--- output:\n${all}")
endif()
if(NOT all MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "output does not match '${EXPECT_REGEX}'\n--- output:\n${all}")
endif()
message(STATUS "exit ${rc} as expected\n${all}")
