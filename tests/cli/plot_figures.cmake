# CLI test of `andi plot` on synthetic logs (a few rows with every column of the F-15 log).
#   -DANDI=path        the andi executable
#   -DHEADER=file      the F-15 log header (tests/sim/f15_log_header.csv)
#   -DWORK=dir         a scratch folder (emptied first)
#   -DMODE=no-gnuplot  PATH emptied: the message names gnuplot-nox, exit 2, nothing written
#   -DMODE=render      every figure of sim1 and sim2 becomes a PNG; refusals of unusable logs.
#                      Prints "SKIPPED:" (ctest marks the test skipped) when gnuplot is absent.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/logs)
file(STRINGS ${HEADER} header LIMIT_COUNT 1)
string(REPLACE "," ";" columns "${header}")
list(LENGTH columns column_count)

# Five rows, t_s = 0..4 s; column k at row r holds ((r * (k + 1)) mod 7) - 3, so curves differ.
set(csv "${header}\n")
foreach(row RANGE 4)
  set(values ${row})
  math(EXPR last "${column_count} - 1")
  foreach(k RANGE 1 ${last})
    math(EXPR v "(${row} * (${k} + 1)) % 7 - 3")
    list(APPEND values ${v})
  endforeach()
  string(REPLACE ";" "," line "${values}")
  string(APPEND csv "${line}\n")
endforeach()
foreach(label sim1 sim1-no-adaptation sim1-no-rss sim1-no-tvc sim2 sim2-no-adaptation)
  file(WRITE ${WORK}/logs/${label}.csv "${csv}")
endforeach()

function(run_andi expect_exit regex)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT "${rc}" STREQUAL "${expect_exit}" OR NOT "${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "`${ARGN}`: expected exit ${expect_exit} and output matching '${regex}', got exit ${rc}:\n"
                        "${out}${err}")
  endif()
  message(STATUS "exit ${rc} as expected: ${out}${err}")
endfunction()

if(MODE STREQUAL "no-gnuplot")
  run_andi(2 "gnuplot not found on PATH; install the Debian package gnuplot-nox"
           ${CMAKE_COMMAND} -E env PATH= ${ANDI} plot sim1 --from ${WORK}/logs --out-dir ${WORK}/out)
  if(EXISTS ${WORK}/out)
    message(FATAL_ERROR "andi plot without gnuplot wrote ${WORK}/out")
  endif()
  return()
endif()

find_program(GNUPLOT gnuplot)
if(NOT GNUPLOT)
  message("SKIPPED: gnuplot is not installed (Debian package gnuplot-nox); the PNG test cannot run")
  return()
endif()

run_andi(0 "fig9: .*fig13: " ${ANDI} plot sim1 --from ${WORK}/logs --out-dir ${WORK}/out)
run_andi(0 "fig14: .*fig18: " ${ANDI} plot sim2 --from ${WORK}/logs --out-dir ${WORK}/out)
foreach(n RANGE 9 18)
  set(png ${WORK}/out/fig${n}.png)
  if(NOT EXISTS ${png} OR NOT EXISTS ${WORK}/out/fig${n}.gp)
    message(FATAL_ERROR "fig${n}: no ${png} or no script beside it")
  endif()
  file(READ ${png} magic LIMIT 8 HEX)
  if(NOT magic STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${png} is not a PNG file (first bytes ${magic})")
  endif()
endforeach()
file(GLOB leftovers ${WORK}/out/*.partial ${WORK}/out/*.tmp)
if(leftovers)
  message(FATAL_ERROR "temporary files left behind: ${leftovers}")
endif()

# The same inputs give the same script, byte for byte.
file(SHA256 ${WORK}/out/fig10.gp first)
run_andi(0 "fig10: " ${ANDI} plot sim1 --figure fig10 --from ${WORK}/logs --out-dir ${WORK}/out)
file(SHA256 ${WORK}/out/fig10.gp second)
if(NOT first STREQUAL second)
  message(FATAL_ERROR "fig10.gp differs between two runs on the same logs")
endif()

# Unusable logs are refused before anything is written: a missing run, a missing column.
file(MAKE_DIRECTORY ${WORK}/partial-logs)
file(WRITE ${WORK}/partial-logs/sim2.csv "${csv}")
run_andi(2 "cannot read file '[^']*sim2-no-adaptation.csv'"
         ${ANDI} plot sim2 --from ${WORK}/partial-logs --out-dir ${WORK}/out-partial)
string(REPLACE "beta_M_deg" "beta_ref_deg" renamed "${csv}")
file(WRITE ${WORK}/partial-logs/sim2-no-adaptation.csv "${csv}")
file(WRITE ${WORK}/partial-logs/sim2.csv "${renamed}")
run_andi(2 "sim2.csv: no column 'beta_M_deg', which fig15 draws"
         ${ANDI} plot sim2 --from ${WORK}/partial-logs --out-dir ${WORK}/out-partial)
if(EXISTS ${WORK}/out-partial)
  message(FATAL_ERROR "andi plot wrote ${WORK}/out-partial although a log was unusable")
endif()
