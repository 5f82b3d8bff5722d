# Runs `andi run SCENARIO --out` twice into two files and requires them byte-identical.
#   -DANDI=path/to/andi -DSCENARIO=name -DOUT=scratch folder
foreach(run a b)
  execute_process(COMMAND ${ANDI} run ${SCENARIO} --out ${OUT}/${run}.csv RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "andi run ${SCENARIO}, run ${run}, exited ${rc}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/a.csv ${OUT}/b.csv RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "two runs of ${SCENARIO} wrote different logs (${OUT}/a.csv, ${OUT}/b.csv)")
endif()
file(SIZE ${OUT}/a.csv bytes)
message(STATUS "${SCENARIO}: two runs, identical logs of ${bytes} bytes")
