# Unit and property tests (Catch2 v2 + RapidCheck), and CLI tests of the `andi` command.
# The folders mirror src/andi/ and src/cli/.
add_library(andi_catch_main OBJECT main.cpp)
target_link_libraries(andi_catch_main PUBLIC Catch2::Catch2)

add_executable(andi_tests)
# Each folder's CMakeLists.txt adds its test sources (the folders mirror src/andi/; build/
# checks the dependencies). Every folder that has one is included, in sorted order.
file(GLOB part_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS */CMakeLists.txt)
list(REMOVE_ITEM part_lists benchmarks/CMakeLists.txt)
list(SORT part_lists)
foreach(part_list ${part_lists})
  get_filename_component(part ${part_list} DIRECTORY)
  add_subdirectory(${part})
endforeach()
target_include_directories(andi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(andi_tests PRIVATE
  ANDI_TRACE_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/trace/fixtures")
target_link_libraries(andi_tests PRIVATE andi_catch_main andi::lib rapidcheck PkgConfig::IPOPT andi_warnings)

catch_discover_tests(andi_tests
  TEST_PREFIX "unit/"
  PROPERTIES ENVIRONMENT "RC_PARAMS=${ANDI_RC_PARAMS}")

add_subdirectory(benchmarks)

# CLI tests: run `andi` and check exit code and output.
set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/trace/fixtures)
function(andi_cli_test name exit_code regex)
  string(REPLACE ";" "|" command "$<TARGET_FILE:andi>;${ARGN}")
  add_test(NAME "cli: ${name}"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" -DEXPECT_EXIT=${exit_code} "-DEXPECT_REGEX=${regex}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_expect.cmake)
endfunction()

# [itest->req~cli-trace~1]
# [itest->req~cli-list~1]
andi_cli_test("andi --help lists the subcommands" 0 "trace.*list|list.*trace" --help)
andi_cli_test("andi without a subcommand is a usage error" 2 "subcommand")
andi_cli_test("andi trace --help" 0 "--root.*--out.*--index" trace --help)
andi_cli_test("andi trace passes a clean tree and writes the matrix" 0
  "4 items \\(3 approved, 1 draft\\), 3 tags in 2 files, 0 defects.*trace-matrix.json"
  trace --root ${fixtures}/clean --index index.md --out ${CMAKE_CURRENT_BINARY_DIR}/trace-clean)
foreach(defect dangling-tag duplicate-id malformed-tag unmet-needs unwanted-coverage malformed-item)
  andi_cli_test("andi trace fails on ${defect}" 1 "${defect}: "
    trace --root ${fixtures}/${defect} --out ${CMAKE_CURRENT_BINARY_DIR}/trace-${defect})
endforeach()
andi_cli_test("andi trace fails on links" 1 "dangling-depends: .*orphan-design: .*missing-rationale: "
  trace --root ${fixtures}/links --out ${CMAKE_CURRENT_BINARY_DIR}/trace-links)
andi_cli_test("andi trace fails on an index ID without an item" 1 "index.md: index-id-missing: index ID 'eq2'"
  trace --root ${fixtures}/index-missing --index index.md --out ${CMAKE_CURRENT_BINARY_DIR}/trace-index)
andi_cli_test("andi trace refuses a root without spec/" 2 "error: no spec/ folder"
  trace --root ${fixtures}/clean/src --out ${CMAKE_CURRENT_BINARY_DIR}/trace-none)
andi_cli_test("andi trace refuses a missing index file" 2 "error: cannot read file"
  trace --root ${fixtures}/clean --index nowhere.md --out ${CMAKE_CURRENT_BINARY_DIR}/trace-none)
andi_cli_test("andi list shows every item with its status" 0
  "req~eq2~1 +draft +spec/section.md:16 +eq2: a draft item"
  list --root ${fixtures}/clean)
andi_cli_test("andi list --status draft" 0 "^req~eq2~1 [^\n]*\n$" list --root ${fixtures}/clean --status draft)
andi_cli_test("andi list rejects an unknown status" 2 "status" list --root ${fixtures}/clean --status done)

# [itest->req~trace-matrix~1]
# The matrix is deterministic: two runs on the same tree give byte-identical files.
add_test(NAME "cli: andi trace writes byte-identical matrices for the same tree"
  COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DROOT=${fixtures}/clean
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/trace-twice -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/trace_twice.cmake)

# [itest->req~cli-run~1]
andi_cli_test("andi run wingrock prints the summary and writes the log" 0
  "tracking error y_M - phi: RMS .* rad.*log: .*wingrock.csv \\(201 rows, 19 columns\\)"
  run wingrock --duration 2 --out ${CMAKE_CURRENT_BINARY_DIR}/wingrock.csv)
andi_cli_test("andi run wingrock-exact-shl reports the Lyapunov function" 0 "Lyapunov function \\(eq38\\)"
  run wingrock-exact-shl --duration 2)
andi_cli_test("andi run refuses an unknown scenario" 2 "scenario" run nowhere)

# [itest->req~cli-compare~1]
andi_cli_test("andi compare: a log against itself is within tolerance" 0 "within tolerance"
  compare ${PROJECT_SOURCE_DIR}/golden/wingrock.approved.csv ${PROJECT_SOURCE_DIR}/golden/wingrock.approved.csv)
andi_cli_test("andi compare: the adaptive run against the baseline is outside, worst column named" 1
  "OUTSIDE tolerance.*worst: "
  compare ${PROJECT_SOURCE_DIR}/golden/wingrock-no-adaptation.approved.csv ${PROJECT_SOURCE_DIR}/golden/wingrock.approved.csv)
andi_cli_test("andi compare: unusable input" 2 "error: cannot read file"
  compare ${PROJECT_SOURCE_DIR}/golden/nowhere.csv ${PROJECT_SOURCE_DIR}/golden/wingrock.approved.csv)

# [itest->req~bounds-report~1]
andi_cli_test("andi bounds reports Theorem 1 beside the simulation" 0
  "Theorem 1 for `wingrock-exact-shl`.*Lambda_1\\^2.*alpha \\(eq40\\).*closed form.*simulated sup"
  bounds --json ${CMAKE_CURRENT_BINARY_DIR}/bounds.json)
andi_cli_test("andi bounds refuses a case without known ideal weights" 2 "no known ideal weights" bounds wingrock)

andi_cli_test("andi trim prints the trim point" 0 "alpha +11\\.49.*thrust +37954" trim)
andi_cli_test("andi trim refuses an untrimmable condition" 2 "failed.*residuals" trim --mach 0.12)

# [itest->req~cli-plot~1]
andi_cli_test("andi plot --help gives the units and an example" 0 "deg/s.*rad/s\\^2.*Example:.*andi plot sim1" plot --help)
andi_cli_test("andi plot without --from: the runs are not available" 2 "runs are not available.*--from DIR"
  plot sim1 --out-dir ${CMAKE_CURRENT_BINARY_DIR}/plot-none)
andi_cli_test("andi plot refuses a figure of the other scenario" 2 "fig14 is a figure of sim2, not of sim1"
  plot sim1 --figure fig14 --from ${CMAKE_CURRENT_BINARY_DIR}/plot-none)
foreach(mode no-gnuplot render)
  add_test(NAME "cli: andi plot on synthetic logs (${mode})"
    COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DHEADER=${CMAKE_CURRENT_SOURCE_DIR}/sim/f15_log_header.csv
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plot-${mode} -DMODE=${mode} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot_figures.cmake)
endforeach()
set_tests_properties("cli: andi plot on synthetic logs (render)" PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")

# Golden trajectories (req~golden-files~1; the tags are in the golden metadata files).
add_test(NAME "golden: every approved trajectory"
  COMMAND andi golden check --golden-dir ${PROJECT_SOURCE_DIR}/golden)

# The real tree: every spec item, every tag and every ID of the reference index.
add_test(NAME "trace: the repository's traceability matrix"
  COMMAND andi trace --root ${PROJECT_SOURCE_DIR} --out ${PROJECT_BINARY_DIR}/trace)
