# dsn~golden-check-until~1: a case with check_until_s is flown and compared only up to that time.
# Copies golden/sim1.* into a scratch folder, sets check_until_s = 2, then: the copy passes and
# says so; a value changed after 2 s is not looked at; a value changed before 2 s fails.
#   -DANDI=path/to/andi -DGOLDEN=golden folder -DOUT=scratch folder
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(READ ${GOLDEN}/sim1.json meta)
string(JSON meta SET "${meta}" check_until_s 2)
string(JSON meta SET "${meta}" check_until_reason "\"test of dsn~golden-check-until~1\"")
file(WRITE ${OUT}/sim1.json "${meta}")
file(STRINGS ${GOLDEN}/sim1.approved.csv rows)

# Writes the approved file with row `index` (0 = the header) given a changed alpha_deg, or unchanged for -1.
function(write_approved index)
  set(text "")
  set(i 0)
  foreach(row IN LISTS rows)
    if(i EQUAL index)
      string(REGEX REPLACE "^([^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,)[^,]*" "\\199" row "${row}")
    endif()
    string(APPEND text "${row}\n")
    math(EXPR i "${i} + 1")
  endforeach()
  file(WRITE ${OUT}/sim1.approved.csv "${text}")
endfunction()

function(check expect_exit expect_regex what)
  execute_process(COMMAND ${ANDI} golden check sim1 --golden-dir ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expect_exit OR NOT out MATCHES "${expect_regex}")
    message(FATAL_ERROR "${what}: exit ${rc} (expected ${expect_exit}), output:\n${out}${err}")
  endif()
  message(STATUS "${what}: exit ${rc} as expected")
endfunction()

write_approved(-1)
check(0 "checked up to t = 2 s of 30 s \\(check_until_s: test of dsn~golden-check-until~1\\).*golden: 1 passed" "the copy")
write_approved(101)  # t = 5 s (row 1 is t = 0, every 0.05 s)
check(0 "golden: 1 passed" "a change at 5 s, after check_until_s")
write_approved(21)   # t = 1 s
check(1 "alpha_deg.*golden: 0 passed, 1 failed" "a change at 1 s, before check_until_s")
