# Runs `andi trace` twice on one tree into two folders and requires identical matrices.
#   -DANDI=path/to/andi -DROOT=tree -DOUT=scratch folder
foreach(run a b)
  execute_process(COMMAND ${ANDI} trace --root ${ROOT} --no-index --out-dir ${OUT}/${run} RESULT_VARIABLE rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "andi trace run ${run} exited ${rc}")
  endif()
endforeach()
foreach(file trace-matrix.md trace-matrix.json)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/a/${file} ${OUT}/b/${file} RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "${file} differs between two runs on the same tree")
  endif()
endforeach()
