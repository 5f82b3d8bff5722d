# Runs `andi run SCENARIO --out` twice into two files and requires them, and the records beside
# them, byte-identical.
#   -DANDI=path/to/andi -DSCENARIO=name -DOUT=scratch folder [-DARGS=further|arguments]
string(REPLACE "|" ";" args "${ARGS}")
foreach(run a b)
  execute_process(COMMAND ${ANDI} run ${SCENARIO} ${args} --out ${OUT}/${run}.csv RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "andi run ${SCENARIO}, run ${run}, exited ${rc}")
  endif()
endforeach()
# The logs, and the records of what the runs flew (dsn~run-log-metadata~1).
foreach(ext csv json)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/a.${ext} ${OUT}/b.${ext} RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "two runs of ${SCENARIO} wrote different files (${OUT}/a.${ext}, ${OUT}/b.${ext})")
  endif()
endforeach()
file(SIZE ${OUT}/a.csv bytes)
message(STATUS "${SCENARIO}: two runs, identical logs of ${bytes} bytes and identical records")
