# Unit and property tests (Catch2 v2 + RapidCheck), and CLI tests of the `andi` command.
# The folders mirror src/andi/ and src/cli/.
add_library(andi_catch_main OBJECT main.cpp)
target_link_libraries(andi_catch_main PUBLIC Catch2::Catch2 andi_test_build)
target_compile_features(andi_catch_main PUBLIC cxx_std_20)
target_include_directories(andi_catch_main PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(andi_tests)
# Each folder's CMakeLists.txt adds its test sources (the folders mirror src/andi/; build/
# checks the dependencies). Every folder that has one is included, in sorted order.
file(GLOB part_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS */CMakeLists.txt)
list(REMOVE_ITEM part_lists benchmarks/CMakeLists.txt fuzz/CMakeLists.txt)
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
  # A test whose filter matches no test case fails instead of passing empty: catch_discover_tests
  # reads the names as a CMake list, so a ';' in a name cut it into a filter that matched nothing,
  # and 38 test cases never ran under ctest until session 8 found them.
  EXTRA_ARGS --warn NoTests
  PROPERTIES ENVIRONMENT "RC_PARAMS=${ANDI_RC_PARAMS}")

if(ANDI_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
add_subdirectory(fuzz)  # replays of the fuzz targets' corpora (tests/fuzz/CMakeLists.txt)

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
  trace --root ${fixtures}/clean --index index.md --out-dir ${CMAKE_CURRENT_BINARY_DIR}/trace-clean)
foreach(defect dangling-tag duplicate-id malformed-tag unmet-needs unwanted-coverage malformed-item)
  andi_cli_test("andi trace fails on ${defect}" 1 "${defect}: "
    trace --root ${fixtures}/${defect} --out-dir ${CMAKE_CURRENT_BINARY_DIR}/trace-${defect})
endforeach()
andi_cli_test("andi trace fails on links" 1 "dangling-depends: .*orphan-design: .*missing-rationale: "
  trace --root ${fixtures}/links --out-dir ${CMAKE_CURRENT_BINARY_DIR}/trace-links)
andi_cli_test("andi trace fails on an index ID without an item" 1 "index.md: index-id-missing: index ID 'eq2'"
  trace --root ${fixtures}/index-missing --index index.md --out-dir ${CMAKE_CURRENT_BINARY_DIR}/trace-index)
andi_cli_test("andi trace refuses a root without spec/" 2 "error: no spec/ folder"
  trace --root ${fixtures}/clean/src --out-dir ${CMAKE_CURRENT_BINARY_DIR}/trace-none)
andi_cli_test("andi trace refuses a missing index file" 2 "error: cannot read file"
  trace --root ${fixtures}/clean --index nowhere.md --out-dir ${CMAKE_CURRENT_BINARY_DIR}/trace-none)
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
  run wingrock --duration-s 2 --out ${CMAKE_CURRENT_BINARY_DIR}/wingrock.csv)
andi_cli_test("andi run wingrock-exact-shl reports the Lyapunov function" 0 "Lyapunov function \\(eq38\\)"
  run wingrock-exact-shl --duration-s 2)
andi_cli_test("andi run refuses an unknown scenario" 2 "scenario" run nowhere)
# [itest->dsn~sim1-lateral-margin~1]
andi_cli_test("andi run sim1 --doublet-rate-deg-s 3: inside the lateral margin, beta stays below 1 deg" 0
  "max \\|beta\\| 0\\.[0-9]+ deg" run sim1 --doublet-rate-deg-s 3 --duration-s 12)
andi_cli_test("andi run refuses the F-15 sensitivity options for wing rock" 2
  "apply to the F-15 scenarios, not to 'wingrock'" run wingrock --damping-scale 0.5)
# [itest->dsn~f15-adaptation-diagnosis~1]
andi_cli_test("andi run sim2 --adaptation-report prints the diagnosis over its window" 0
  "adaptation diagnosis of sim2 over \\[10, 12\\] s.*\\| beta \\|.*V: training"
  run sim2 --adaptation-report --duration-s 12 --report-window-s 10,12)
# [itest->dsn~sweep-parameters~1]
# [itest->dsn~run-log-metadata~1]
andi_cli_test("andi run names every value that differs from the scenario's defaults" 0
  "changed from the scenario's defaults \\(dsn~run-log-metadata~1\\): duration_s=0.5 s controller.roll_q=10 1/s controller.nn.alpha=0 controller.hedge=0"
  run sim2 --duration-s 0.5 --set controller.roll_q=10 --set controller.nn.alpha=0 --set controller.hedge=0)
# The record beside the log (dsn~run-log-metadata~1): an F-15 run with a parameter set and the
# wing rock with its own options.
add_test(NAME "cli: andi run --out writes what an F-15 run flew beside its log"
  COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> "-DARGS=sim2|--duration-s|0.5|--set|controller.roll_q=10"
          "-DEXPECT=scenario=sim2|log/rows=51|duration_s=0.5|parameters/controller.roll_q/value=10.0|parameters/controller.roll_q/unit=1/s|changed_from_scenario/0/name=duration_s|changed_from_scenario/0/scenario_default=20.0|changed_from_scenario/1/name=controller.roll_q|configuration/rss=ON"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/metadata-sim2 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_metadata.cmake)
add_test(NAME "cli: andi run --out writes what a wing-rock run flew beside its log"
  COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> "-DARGS=wingrock|--duration-s|1|--no-adaptation|--seed|3"
          "-DEXPECT=scenario=wingrock|log/rows=101|changed_from_scenario/0/name=duration_s|changed_from_scenario/1/name=adaptation|changed_from_scenario/2/name=seed|changed_from_scenario/2/value=3.0|configuration/adaptation=OFF"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/metadata-wingrock -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_metadata.cmake)
andi_cli_test("andi run refuses an unknown parameter and names the known ones" 2
  "unknown parameter 'controller.roll' \\(known: adaptation, rss, tvc, seed"
  run sim2 --duration-s 0.5 --set controller.roll=3)
andi_cli_test("andi run refuses a parameter outside its range" 2
  "parameter controller.roll_q = 0 \\(1/s\\) is not in \\(0, 1000\\]" run sim2 --duration-s 0.5 --set controller.roll_q=0)
andi_cli_test("andi run refuses a switch that is not 0 or 1" 2
  "parameter controller.hedge = 0.5 \\(0/1\\) is not a whole number in \\[0, 1\\]" run sim2 --set controller.hedge=0.5)
andi_cli_test("andi run refuses --set for wing rock" 2
  "apply to the F-15 scenarios, not to 'wingrock'" run wingrock --set controller.e_modification=1)
andi_cli_test("andi run refuses the doublet options for sim2" 2 "apply to sim1 and its variants, not to 'sim2'"
  run sim2 --doublet-start-s 8)
andi_cli_test("andi run refuses a negative damping scale" 2 "--damping-scale: Value -1 not in range"
  run sim1 --damping-scale -1)

# [itest->req~cli-compare~1]
set(compare_fixtures_early ${CMAKE_CURRENT_SOURCE_DIR}/cli/fixtures/compare)
andi_cli_test("andi compare: a log against itself is within tolerance" 0 "within tolerance"
  compare ${PROJECT_SOURCE_DIR}/golden/wingrock.approved.csv ${PROJECT_SOURCE_DIR}/golden/wingrock.approved.csv)
andi_cli_test("andi compare: the adaptive run against the baseline is outside, worst column named" 1
  "OUTSIDE tolerance.*worst: "
  compare ${PROJECT_SOURCE_DIR}/golden/wingrock-no-adaptation.approved.csv ${PROJECT_SOURCE_DIR}/golden/wingrock.approved.csv)
# Issue 20, finding 8: against a golden file, its case's own tolerances, said first.
andi_cli_test("andi compare: against a golden file, the case's own tolerances, said in the first line" 0
  "^tolerances: the golden case's own, from [^\n]*golden/wingrock.json.*within tolerance"
  compare ${PROJECT_SOURCE_DIR}/golden/wingrock.approved.csv ${PROJECT_SOURCE_DIR}/golden/wingrock.approved.csv)
andi_cli_test("andi compare: without --tolerances and not a golden file, exact, said in the first line" 0
  "^tolerances: none given: exact comparison" compare ${compare_fixtures_early}/ours.csv ${compare_fixtures_early}/ours.csv)
andi_cli_test("andi compare: unusable input" 2 "error: cannot read file"
  compare ${PROJECT_SOURCE_DIR}/golden/nowhere.csv ${PROJECT_SOURCE_DIR}/golden/wingrock.approved.csv)

# [itest->req~compare-column-map~1]
# [itest->req~compare-stages~1]
set(compare_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/cli/fixtures/compare)
andi_cli_test("andi compare --map: another tool's names mapped onto ours" 0 "within tolerance"
  compare ${compare_fixtures}/ours.csv ${compare_fixtures}/theirs.csv --map ${compare_fixtures}/map.json)
andi_cli_test("andi compare --map: the report names the first stage that departs" 1
  "first departure: stage NN, column nu_ad_rad_s2 at t = 0.01.*\\[command\\].*\\[NN\\].*\\[plant\\]"
  compare ${compare_fixtures}/ours.csv ${compare_fixtures}/theirs-nn-off.csv --map ${compare_fixtures}/map.json)
andi_cli_test("andi compare --map: a mapped name not in the log is unusable input" 2 "column map .*map.json: column 'nn_output' is not in the log"
  compare ${compare_fixtures}/ours.csv ${compare_fixtures}/ours.csv --map ${compare_fixtures}/map.json)

# [itest->req~cli-eval~1]
# [itest->req~eval-input-validation~1]
set(eval_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/cli/fixtures/eval)
andi_cli_test("andi eval --list names the items" 0 "eq10.*eq13.*eq14.*thm1.*atmosphere.*aero-buildup.*fig3" eval --list)
andi_cli_test("andi eval --schema gives shapes and units" 0 "\"name\": \"omega_n\".*\"unit\": \"rad/s\"" eval eq74 --schema)
andi_cli_test("andi eval fig3 evaluates a JSON file" 0 "\"pitch_rad\": 0.3,.*\"yaw_rad\": 0.178457187904"
  eval fig3 --input ${eval_fixtures}/fig3.json)
andi_cli_test("andi eval: malformed JSON is refused with line and column" 2 "eval fig3: malformed JSON at line 3, column 14"
  eval fig3 --input ${eval_fixtures}/malformed.json)
andi_cli_test("andi eval: a missing field is named" 2 "eval fig3: input 'radius_rad' is missing"
  eval fig3 --input ${eval_fixtures}/missing-field.json)
andi_cli_test("andi eval: an unknown item" 2 "unknown item 'eq99'" eval eq99 --input ${eval_fixtures}/fig3.json)
# Issue 20, finding 8: the checks the schemas state, messages that name the field and the value.
andi_cli_test("andi eval eq13: a P that is not symmetric is refused with its asymmetry and the threshold" 2
  "eval eq13: input 'P' = .* is not symmetric: \\|\\|P - P\\^T\\|\\|_F = 0.0141 exceeds the rounding allowance 100 n eps \\|\\|P\\|\\|_F = "
  eval eq13 --input ${eval_fixtures}/eq13-asymmetric-P.json)
andi_cli_test("andi eval eq13: an indefinite P is refused" 2 "eval eq13: input 'P' = .* is not positive definite: its smallest eigenvalue is -1"
  eval eq13 --input ${eval_fixtures}/eq13-indefinite-P.json)
andi_cli_test("andi eval eq13: mu_0 other than 1 is refused" 2 "eval eq13: input 'mu' = .* has mu\\[0\\] = 2: mu\\[0\\] is the bias input of eq10 and must be 1"
  eval eq13 --input ${eval_fixtures}/eq13-bias-not-1.json)
andi_cli_test("andi eval eq13: an E_hat one entry too long is the field named" 2
  "eval eq13: input 'E_hat' has 3 entries, expected r_t = 2 \\(r_t = 2 from 'P'\\)"
  eval eq13 --input ${eval_fixtures}/eq13-E_hat-too-long.json)
andi_cli_test("andi eval eq14: a Q that is not symmetric is refused with its asymmetry and the threshold" 2
  "Q is not symmetric: \\|\\|Q - Q\\^T\\|\\|_F = 0.00141 exceeds the rounding allowance 100 n eps \\|\\|Q\\|\\|_F = "
  eval eq14 --input ${eval_fixtures}/eq14-asymmetric-Q.json)
andi_cli_test("andi eval --schema states the conditions beyond shapes and ranges" 0
  "\"conditions\": \\[[^]]*signs \\(\\+, -, -\\)[^]]*reciprocal condition number[^]]*at least 1e-3" eval eq68 --schema)
andi_cli_test("andi eval: a key given twice is refused" 2 "eval fig3: duplicate key 'pitch_rad' in the object at / \\(the top level\\)"
  eval fig3 --input ${eval_fixtures}/fig3-duplicate-key.json)
andi_cli_test("andi eval: --input given a folder names it" 2 "cannot read file '[^']*fixtures/eval': it is a folder"
  eval fig3 --input ${eval_fixtures})
andi_cli_test("andi eval <item> --make-vectors --out-dir writes DIR/<item>.json" 0 "wrote [^\n]*eval-out-dir/fig3.json"
  eval fig3 --make-vectors --out-dir ${CMAKE_CURRENT_BINARY_DIR}/eval-out-dir)
andi_cli_test("andi eval: --out-dir without --make-vectors is refused" 2 "--out-dir applies to --make-vectors only"
  eval fig3 --input ${eval_fixtures}/fig3.json --out-dir ${CMAKE_CURRENT_BINARY_DIR}/eval-out-dir)

# The conformance suite (req~conformance-vectors~1) against the library, and seeded defects.
# [itest->req~conformance-vectors~1]
# [itest->req~cli-conform~1]
andi_cli_test("andi conform golden/vectors: every vector of every item" 0 "conform: [0-9]+ items, [0-9]+ vectors, 0 items failed"
  conform ${PROJECT_SOURCE_DIR}/golden/vectors)
function(andi_conform_defect name mode path exit_code regex)
  add_test(NAME "cli: andi conform catches ${name}"
    COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DVECTORS=${PROJECT_SOURCE_DIR}/golden/vectors/fig3.json
            "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/conform-${mode}" -DMODE=${mode} "-DJSON_PATH=${path}"
            -DEXPECT_EXIT=${exit_code} "-DEXPECT_REGEX=${regex}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/conform_defect.cmake)
endfunction()
andi_conform_defect("a sign flipped in a vector" flip "vectors|1|output|yaw_rad" 1
  "FAIL fig3.*fig3 vector 'inside the disc: unchanged':.*field 'yaw_rad'")
andi_conform_defect("a missing field" remove "vectors|2|output|pitch_rad" 1
  "FAIL fig3.*unexpected field 'pitch_rad'")
andi_conform_defect("nothing in an exact copy of the results" results "" 0 "ok   fig3: [0-9]+ vectors, 0 failed")
# Issue 20, finding 8: some fields only; a yaw flipped is then not compared, a field that is not
# an output is unusable input.
add_test(NAME "cli: andi conform --fields compares only the fields named"
  COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DVECTORS=${PROJECT_SOURCE_DIR}/golden/vectors/fig3.json
          "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/conform-fields" -DMODE=flip "-DJSON_PATH=vectors|1|output|yaw_rad"
          "-DEXTRA=--fields|pitch_rad" -DEXPECT_EXIT=0 "-DEXPECT_REGEX=ok   fig3: [0-9]+ vectors, 0 failed \\(fields pitch_rad only\\)"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/conform_defect.cmake)
add_test(NAME "cli: andi conform --fields refuses a field that is not an output"
  COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DVECTORS=${PROJECT_SOURCE_DIR}/golden/vectors/fig3.json
          "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/conform-fields-unknown" -DMODE=results "-DJSON_PATH="
          "-DEXTRA=--fields|roll_rad" -DEXPECT_EXIT=2 "-DEXPECT_REGEX=conform fig3: 'roll_rad' is not an output of fig3 \\(the outputs are pitch_rad, yaw_rad\\)"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/conform_defect.cmake)
andi_cli_test("andi conform: a malformed vector file is unusable, with line and column" 2
  "fig3.json: malformed JSON at line 3, column 22" conform ${CMAKE_CURRENT_SOURCE_DIR}/cli/fixtures/conform-malformed)
andi_cli_test("andi conform: a missing folder is unusable" 2 "is not a folder" conform ${CMAKE_CURRENT_SOURCE_DIR}/cli/nowhere)
# Issue 20, findings 4-6: faults of a results folder are findings of their item; the others
# still get their verdicts.
# [itest->dsn~json-non-finite-results~1]
function(andi_conform_results name mode exit_code regex)
  add_test(NAME "cli: andi conform --results: ${name}"
    COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DGOLDEN=${PROJECT_SOURCE_DIR}/golden/vectors
            "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/conform-results-${mode}" -DMODE=${mode}
            -DEXPECT_EXIT=${exit_code} "-DEXPECT_REGEX=${regex}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/conform_results.cmake)
endfunction()
andi_conform_results("a missing results file fails its item, the others get verdicts" missing 1
  "FAIL eq74: [0-9]+ vectors, none checked.*eq74: no results file '[^']*eq74.json'.*ok   fig3: [0-9]+ vectors, 0 failed.*conform: 2 items, [0-9]+ vectors, 1 items failed")
andi_conform_results("a NaN as Python writes it fails that vector only" nan 1
  "ok   eq74: .*FAIL fig3: [0-9]+ vectors, 1 failed.*fig3 vector '[^']+': field 'yaw_rad' is NaN, expected ")
andi_conform_results("-Infinity as Python writes it fails that vector only" infinity 1
  "FAIL fig3: [0-9]+ vectors, 1 failed.*fig3 vector '[^']+': field 'yaw_rad' is -Infinity, expected ")
andi_conform_results("a results file of another item" item 1
  "FAIL fig3: .*fig3: the results file is for item 'eq10', not 'fig3'")

# [itest->req~bounds-report~1]
andi_cli_test("andi bounds reports Theorem 1 beside the simulation" 0
  "Theorem 1 for `wingrock-exact-shl`.*Lambda_1\\^2.*alpha \\(eq40\\).*closed form.*simulated sup"
  bounds --out-json ${CMAKE_CURRENT_BINARY_DIR}/bounds.json)
andi_cli_test("andi bounds refuses a case without known ideal weights" 2 "no known ideal weights" bounds wingrock)
# [itest->dsn~bounds-f15-constants~1]
andi_cli_test("andi bounds sim2 reports Theorem 1 for every F-15 channel" 0
  "Theorem 1 for `sim2`.*\\| p_s \\| 1 \\|.*\\| alpha \\| 2 \\|.*\\| beta \\| 2 \\|.*sim sup"
  bounds sim2 --ipopt-starts 1 --out-json ${CMAKE_CURRENT_BINARY_DIR}/bounds-sim2.json)

andi_cli_test("andi trim prints the trim point" 0 "alpha +11\\.49.*thrust +37954" trim)
andi_cli_test("andi trim refuses an untrimmable condition" 2 "failed.*residuals" trim --mach 0.12)

# [itest->req~cli-plot~1]
andi_cli_test("andi plot --help gives the units and an example" 0 "deg/s.*rad/s\\^2.*Example:.*andi plot sim1" plot --help)
andi_cli_test("andi plot refuses a figure of the other scenario" 2 "fig14 is a figure of sim2, not of sim1"
  plot sim1 --figure fig14 --from ${CMAKE_CURRENT_BINARY_DIR}/plot-none)
foreach(mode no-gnuplot render)
  add_test(NAME "cli: andi plot on synthetic logs (${mode})"
    COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DHEADER=${CMAKE_CURRENT_SOURCE_DIR}/sim/f15_log_header.csv
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plot-${mode} -DMODE=${mode} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot_figures.cmake)
endforeach()
set_tests_properties("cli: andi plot on synthetic logs (render)" PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")

# The claims table of Section VI.B (req~sim-claims~1): the README's table is what `andi claims`
# gives now (regenerate: build/release/andi claims --update README.md).
# [itest->req~sim-claims~1]
andi_cli_test("andi claims --help names the runs and the regeneration command" 0 "sim1-no-rss.*--update README.md" claims --help)
andi_cli_test("andi claims refuses a file without the claims markers before flying" 2 "markers .* are missing"
  claims --check ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_expect.cmake)
# The same test flies sim1, sim2 and the configurations of Fig. 9 and measures every figure's
# criteria on them:
# [itest->req~fig1~1]
# [itest->req~fig9~1]
# [itest->req~fig10~1]
# [itest->req~fig11~1]
# [itest->req~fig12~1]
# [itest->req~fig13~1]
# [itest->req~fig14~1]
# [itest->req~fig15~1]
# [itest->req~fig16~1]
# [itest->req~fig17~1]
# [itest->req~fig18~1]
# [itest->dsn~sim-setup-figure-acceptance~1]
# [itest->dsn~fig9-run-configurations~1]
# [itest->dsn~fig11-lateral-deflections~1]
# [itest->dsn~fig13-true-inversion-error~1]
add_test(NAME "claims: the README's table is what andi claims gives" COMMAND andi claims --check ${PROJECT_SOURCE_DIR}/README.md)
# Bad input (req~robust-bad-input~1): one test per class and command, each expecting exit 2 and a
# message that names what, where and which value; EXPECT_ABSENT paths must not exist afterwards
# (no partial output). The README's robustness table lists the same classes.
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad-input)
set(bad_out ${CMAKE_CURRENT_BINARY_DIR}/bad-input)
file(MAKE_DIRECTORY ${bad_out}/an-existing-folder)
function(andi_bad_input_test name regex)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "ABSENT;COMMAND")
  string(REPLACE ";" "|" command "$<TARGET_FILE:andi>;${arg_COMMAND}")
  string(REPLACE ";" "|" absent "${arg_ABSENT}")
  add_test(NAME "bad input: ${name}"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" -DEXPECT_EXIT=2 "-DEXPECT_REGEX=${regex}" "-DEXPECT_ABSENT=${absent}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_expect.cmake)
endfunction()
# [itest->req~robust-bad-input~1]
# [itest->dsn~cli-finite-options~1]
# [itest->dsn~cli-log-needs-rows~1]
# [itest->dsn~json-errors-name-the-place~1]
andi_bad_input_test("compare, a non-numeric cell" "non-numeric.csv:3: column 'x': 'abc' is not a finite number"
  COMMAND compare ${bad}/good.csv ${bad}/non-numeric.csv)
andi_bad_input_test("compare, a ragged row" "ragged.csv:3: 3 values for 2 columns" COMMAND compare ${bad}/ragged.csv ${bad}/good.csv)
andi_bad_input_test("compare, a NaN cell" "nan-cell.csv:3: column 'x': 'nan' is not a finite number"
  COMMAND compare ${bad}/good.csv ${bad}/nan-cell.csv)
andi_bad_input_test("compare, a number past double's range" "overflow-cell.csv:3: column 'x': '1e400' is not a finite number"
  COMMAND compare ${bad}/good.csv ${bad}/overflow-cell.csv)
andi_bad_input_test("compare, a header without rows" "header-only.csv: no data rows after the header"
  COMMAND compare ${bad}/header-only.csv ${bad}/header-only.csv)
# Found by the csv fuzz target (finding F6, fixed): parse_csv refuses a header line of only CR LF.
andi_bad_input_test("compare, a header line of only CR LF" "lone-crlf.csv:1: column 1: the header line is empty"
  COMMAND compare ${bad}/lone-crlf.csv ${bad}/good.csv)
andi_bad_input_test("compare, an empty file" "empty.csv: no header line" COMMAND compare ${bad}/empty.csv ${bad}/good.csv)
andi_bad_input_test("compare, a column named twice" "duplicate-column.csv:1: column name 'x' appears twice"
  COMMAND compare ${bad}/duplicate-column.csv ${bad}/good.csv)
andi_bad_input_test("compare, a missing file" "cannot read file '[^']*nowhere.csv'" COMMAND compare ${bad}/nowhere.csv ${bad}/good.csv)
andi_bad_input_test("compare, malformed tolerances JSON" "tolerances [^ ]*tolerances-malformed.json: malformed JSON at line 1, column 38: syntax error"
  COMMAND compare ${bad}/good.csv ${bad}/good.csv --tolerances ${bad}/tolerances-malformed.json)
andi_bad_input_test("compare, a negative tolerance" "tolerances-negative.json default: 'atol' must be a number >= 0"
  COMMAND compare ${bad}/good.csv ${bad}/good.csv --tolerances ${bad}/tolerances-negative.json)
andi_bad_input_test("compare, a tolerance that is not a number" "tolerances-string.json default: 'atol' must be a number >= 0"
  COMMAND compare ${bad}/good.csv ${bad}/good.csv --tolerances ${bad}/tolerances-string.json)
andi_bad_input_test("compare, an unknown tolerance key" "tolerances-unknown-key.json default: unknown key 'rtool'"
  COMMAND compare ${bad}/good.csv ${bad}/good.csv --tolerances ${bad}/tolerances-unknown-key.json)
# Finding F2, fixed: a number past double's range is an andi::Error naming the file, line and column.
andi_bad_input_test("compare, a tolerance past double's range"
  "error: tolerances [^ ]*tolerances-overflow.json: malformed JSON at line 2, column 23: number overflow parsing '1e400'"
  COMMAND compare ${bad}/good.csv ${bad}/good.csv --tolerances ${bad}/tolerances-overflow.json)
andi_bad_input_test("compare, malformed column map JSON" "column map [^ ]*map-malformed.json: malformed JSON at line 2, column 1"
  COMMAND compare ${bad}/good.csv ${bad}/good.csv --map ${bad}/map-malformed.json)
andi_bad_input_test("eval, a number past double's range"
  "eval fig3: malformed JSON at line 1, column 31: number overflow parsing '1e400' \\(not a finite double\\)"
  COMMAND eval fig3 --input ${bad}/eval-overflow.json)
andi_bad_input_test("run, an unknown scenario" "scenario: nowhere not in" COMMAND run nowhere)
andi_bad_input_test("run, a NaN duration" "--duration-s: Value nan is not a finite number in \\[0.01, 1000\\] s"
  COMMAND run wingrock --duration-s nan)
andi_bad_input_test("run, an infinite duration" "--duration-s: Value inf is not a finite number in" COMMAND run wingrock --duration-s inf)
andi_bad_input_test("run, a negative duration" "--duration-s: Value -1 is not a finite number in" COMMAND run wingrock --duration-s -1)
andi_bad_input_test("run, a duration too long to keep in memory"
  "--duration-s: Value 1e300 is not a finite number in \\[0.01, 1000\\] s: .*keeps every frame's row in memory"
  COMMAND run wingrock --duration-s 1e300)
andi_bad_input_test("run, a duration shorter than a frame" "--duration-s: Value 1e-300 is not a finite number in .*one 10 ms frame"
  COMMAND run wingrock --duration-s 1e-300)
andi_bad_input_test("run, a seed that is not an integer" "Could not convert: --seed = 1.5" COMMAND run wingrock --seed 1.5)
andi_bad_input_test("run, zero substeps" "--substeps: Value 0 not in range 1 to 1000" COMMAND run wingrock --substeps 0)
andi_bad_input_test("run, a seed that is not a number" "--seed: Value one is not a finite number > 0" COMMAND run wingrock --seed one)
andi_bad_input_test("run, a zero seed" "--seed: Value 0 is not a finite number > 0" COMMAND run wingrock --seed 0)
andi_bad_input_test("run, an output folder that cannot be made" "cannot create folder '[^']*good.csv'"
  COMMAND run wingrock --duration-s 0.1 --out ${bad}/good.csv/log.csv)
andi_bad_input_test("run, an output path that is a folder" "cannot rename '[^']*an-existing-folder.tmp'"
  COMMAND run wingrock --duration-s 0.1 --out ${bad_out}/an-existing-folder ABSENT ${bad_out}/an-existing-folder.tmp)
andi_bad_input_test("golden check, an unknown case" "unknown scenario 'nowhere'" COMMAND golden check nowhere --golden-dir ${bad}/golden-empty)
andi_bad_input_test("golden check, a folder without golden files" "no golden files in '[^']*golden-empty'"
  COMMAND golden check --golden-dir ${bad}/golden-empty)
andi_bad_input_test("golden check, malformed metadata" "golden metadata '[^']*golden-bad-meta/wingrock.json': malformed JSON"
  COMMAND golden check --golden-dir ${bad}/golden-bad-meta)
andi_bad_input_test("golden check, a tolerance past double's range in the metadata"
  "golden metadata '[^']*golden-overflow-meta/wingrock.json': malformed JSON at line 3, column 53: number overflow"
  COMMAND golden check --golden-dir ${bad}/golden-overflow-meta)
andi_bad_input_test("golden check, an approved log without rows" "golden-no-rows/wingrock.approved.csv: no data rows after the header"
  COMMAND golden check --golden-dir ${bad}/golden-no-rows ABSENT ${bad}/golden-no-rows/wingrock.received.csv)
andi_bad_input_test("golden check, a check_until_s that is not a positive number"
  "golden-bad-check-until/sim1.json': .check_until_s. must be a number > 0, not -9"
  COMMAND golden check --golden-dir ${bad}/golden-bad-check-until)
andi_bad_input_test("run, a log interval on the wing-rock benchmark" "applies to the F-15 scenarios only"
  COMMAND run wingrock --log-every 5)
andi_bad_input_test("golden bless without a scenario" "scenario is required" COMMAND golden bless --golden-dir ${bad_out})
add_test(NAME "bad input: golden bless, a metadata file that cannot be written leaves neither file"
  COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DWORK=${bad_out}/bless-full-disk
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bless_full_disk.cmake)
andi_bad_input_test("bounds, a NaN radius" "--radius: Value nan is not a finite number in \\(0, 1e6\\]" COMMAND bounds --radius nan)
andi_bad_input_test("bounds, a negative radius" "--radius: Value -3 is not a finite number in \\(0, 1e6\\]" COMMAND bounds --radius -3)
andi_bad_input_test("bounds, a radius whose square overflows" "--radius: Value 1e300 is not a finite number in \\(0, 1e6\\]: .*overflow"
  COMMAND bounds --radius 1e300)
andi_bad_input_test("bounds, an unknown case" "unknown scenario 'nowhere'" COMMAND bounds nowhere)
andi_bad_input_test("trim, a NaN Mach number" "--mach: Value nan is not a finite number in \\(0, 1\\]" COMMAND trim --mach nan)
andi_bad_input_test("trim, a Mach number the aerodynamic model does not cover" "--mach: Value 1e300 is not a finite number in \\(0, 1\\]: .*no Mach terms"
  COMMAND trim --mach 1e300)
andi_bad_input_test("trim, a NaN altitude" "--altitude-m: Value nan is not a finite number" COMMAND trim --altitude-m nan)
andi_bad_input_test("trim, an altitude out of range" "--altitude-m: Value 30000 not in range" COMMAND trim --altitude-m 30000)
andi_bad_input_test("trace, an output folder that cannot be made" "cannot create folder '[^']*good.csv'"
  COMMAND trace --root ${fixtures}/clean --no-index --out-dir ${bad}/good.csv)
andi_bad_input_test("list, a root without spec/" "no spec/ folder in '[^']*bad-input'" COMMAND list --root ${bad})

# Determinism (req~robust-determinism~1): the same run twice, byte-identical logs, through the CLI.
# [itest->req~robust-determinism~1]
foreach(scenario wingrock wingrock-exact-shl)
  add_test(NAME "cli: andi run ${scenario} twice gives byte-identical logs"
    COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DSCENARIO=${scenario} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/twice-${scenario}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_twice.cmake)
endforeach()
# The F-15 golden path: the adaptive cases, the most sensitive ones, logged as their golden files are.
foreach(scenario sim1 sim2)
  add_test(NAME "cli: andi run ${scenario} --log-every 5 twice gives byte-identical logs"
    COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DSCENARIO=${scenario} "-DARGS=--log-every|5"
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/twice-${scenario} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_twice.cmake)
endforeach()

# Floating-point traps (dsn~test-fp-traps~1): a NaN made in a test kills it with SIGFPE (under
# ASan, Catch2 reports it and ASan's own SIGFPE handler then aborts).
# [utest->dsn~test-fp-traps~1]
add_test(NAME "fp traps: a NaN born in a test fails it with SIGFPE"
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:andi_tests>|[.fp-trap-demo]" "-DEXPECT_EXIT=Floating-point exception|Subprocess aborted"
          "-DEXPECT_REGEX=SIGFPE - Floating point error signal" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_expect.cmake)

# Golden trajectories (req~golden-files~1; the tags are in the golden metadata files): one test
# per case, so that ctest -j runs them side by side and names the case that fails.
file(GLOB golden_metadata CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/golden/*.json)
foreach(meta ${golden_metadata})
  get_filename_component(golden_case ${meta} NAME_WE)
  add_test(NAME "golden: ${golden_case}"
    COMMAND andi golden check ${golden_case} --golden-dir ${PROJECT_SOURCE_DIR}/golden)
endforeach()
# [itest->dsn~golden-check-until~1]
add_test(NAME "golden: check_until_s limits the check to the stated time"
  COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DGOLDEN=${PROJECT_SOURCE_DIR}/golden
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/golden-check-until -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_check_until.cmake)

# The real tree: every spec item, every tag and every ID of the reference index.
add_test(NAME "trace: the repository's traceability matrix"
  COMMAND andi trace --root ${PROJECT_SOURCE_DIR} --out-dir ${PROJECT_BINARY_DIR}/trace)

# andi sweep (req~cli-sweep~1): the parameter list, a small sweep run twice with different
# thread counts and as merged shards, compared byte for byte (tests/sim/sweep_cli.cmake).
# [itest->req~cli-sweep~1]
# [itest->dsn~sweep-runs~1]
# [itest->dsn~sweep-parameters~1]
andi_cli_test("andi sweep --list-parameters lists names, units, defaults and ranges" 0
  "controller.roll_q \\[1/s\\] default 37.03703703703704, range \\(0, 1000\\]" sweep --list-parameters)
andi_cli_test("andi sweep run refuses an unknown parameter in the file" 2 "unknown parameter 'controller.q'"
  sweep run ${CMAKE_CURRENT_SOURCE_DIR}/sim/sweep-bad-parameter.json --out ${CMAKE_CURRENT_BINARY_DIR}/sweep-bad)
andi_cli_test("andi sweep plot draws a heat map with gnuplot" 0 "wrote .*sweep-plot.png \\(gnuplot script"
  sweep plot ${CMAKE_CURRENT_SOURCE_DIR}/sim/sweep-plot.csv --x adaptation --y sim1.doublet_rate_deg_s
  --metric max_abs_beta_deg --out ${CMAKE_CURRENT_BINARY_DIR}/sweep-plot.png)
# The gain scan of andi bounds first-order-exact-shl (Theorem 1 has no bound in 7 of its 24 cells): gnuplot
# refused such a script until every cell was written, holes as NaN.
andi_cli_test("andi sweep plot draws a grid with holes: the gain scan of Theorem 1" 0 "wrote .*sweep-plot-holes.png"
  sweep plot ${PROJECT_SOURCE_DIR}/docs/figures/gain-scan.csv --x kappa --y gamma --metric theorem_zeta_bound
  --out ${CMAKE_CURRENT_BINARY_DIR}/sweep-plot-holes.png)
andi_cli_test("andi sweep plot names the columns when one is unknown" 2 "no column 'beta' \\(columns: adaptation"
  sweep plot ${CMAKE_CURRENT_SOURCE_DIR}/sim/sweep-plot.csv --x adaptation --y beta --metric max_abs_beta_deg
  --out ${CMAKE_CURRENT_BINARY_DIR}/sweep-plot-bad.png)
add_test(NAME "cli: andi sweep: threads and merged shards give the same bytes"
  COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DSWEEP=${CMAKE_CURRENT_SOURCE_DIR}/sim/sweep-small.json
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sweep-cli -P ${CMAKE_CURRENT_SOURCE_DIR}/sim/sweep_cli.cmake)

# The sweep sharded on a real Slurm (dsn~sweep-runs~1): registered where Slurm and munge are
# installed and we are root (CI installs both: .ci/install-packages); elsewhere it does not exist,
# and configure says so.
find_program(ANDI_SBATCH sbatch)
find_program(ANDI_SLURMCTLD slurmctld PATHS /usr/sbin)
find_program(ANDI_MUNGED munged PATHS /usr/sbin)
execute_process(COMMAND id -u OUTPUT_VARIABLE andi_uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(ANDI_SBATCH AND ANDI_SLURMCTLD AND ANDI_MUNGED AND andi_uid STREQUAL "0")
  # [itest->dsn~sweep-runs~1]
  add_test(NAME "slurm: a 4-task array of andi sweep, merged, is the local run's bytes"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/sweep_on_slurm.sh $<TARGET_FILE:andi>
            ${CMAKE_CURRENT_SOURCE_DIR}/sim/sweep-small.json ${CMAKE_CURRENT_BINARY_DIR}/slurm ${PROJECT_SOURCE_DIR})
  set_tests_properties("slurm: a 4-task array of andi sweep, merged, is the local run's bytes" PROPERTIES RUN_SERIAL TRUE TIMEOUT 180)
else()
  message(STATUS "andi: Slurm or munge not installed, or not root: the Slurm sweep test is not registered")
endif()

# The reviewer's dossier (req~andi-report~1): usage, findings on a tree with a trace defect, two
# runs on the source tree byte-identical (their first dossier, report/a, is the fixture of the
# link check and of the browser check), every link resolving, and the page rendered in headless
# Chromium (dsn~report-browser-check~1), which fails with a message when chromium is missing.
# [itest->req~andi-report~1]
# [itest->dsn~report-pieces~1]
andi_cli_test("andi report --help names the pieces, the options and an example" 0
  "trace matrix.*claims.*Figs. 9-18 with --figures.*--out.*--root.*--figures.*andi report --out-dir build/report" report --help)
andi_cli_test("andi report without --out-dir is a usage error" 2 "--out-dir is required" report)
# [itest->dsn~report-only~1]
andi_cli_test("andi report --only takes the pieces by name and refuses an unknown one" 2
  "--only: figure not in \\{trace,claims,bounds,golden,figures,conformance,coverage,robustness\\}"
  report --only trace,figure --out-dir ${bad_out}/report-only)
andi_bad_input_test("report, --out-dir that is a file" "report: --out-dir '[^']*CMakeLists.txt' is not a folder"
  COMMAND report --out-dir ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
andi_bad_input_test("report, a root without spec/" "no spec/ folder"
  ABSENT ${bad_out}/report-no-spec
  COMMAND report --root ${fixtures}/clean/src --out-dir ${bad_out}/report-no-spec)
add_test(NAME "cli: andi report exits 1 on a trace defect, and the dossier says so at the top"
  COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DROOT=${fixtures}/dangling-tag
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report-findings -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_findings.cmake)
# In the sanitizer and coverage trees the dossier is made once: every piece of it still runs
# under ASan and UBSan, or with the counters, and a second run counts no line the first did not
# (under the sanitizers a run costs about ten times the release tree's 16 CPU-s). Its
# determinism is the release tree's test.
if(ANDI_SANITIZE OR ANDI_COVERAGE)
  set(report_test "cli: andi report makes the dossier with its figures")
  set(report_once -DONCE=ON)
else()
  set(report_test "cli: andi report twice gives byte-identical dossiers")
  set(report_once)
endif()
add_test(NAME ${report_test}
  COMMAND ${CMAKE_COMMAND} -DANDI=$<TARGET_FILE:andi> -DROOT=${PROJECT_SOURCE_DIR} ${report_once}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_twice.cmake)
set_tests_properties(${report_test} PROPERTIES FIXTURES_SETUP andi_report_dossier TIMEOUT 900)
add_test(NAME "cli: andi report: every relative href and src of the page names a file of the dossier"
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_BINARY_DIR}/report/a -DLINKS_ONLY=ON
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_page_check.cmake)
set_tests_properties("cli: andi report: every relative href and src of the page names a file of the dossier"
  PROPERTIES FIXTURES_REQUIRED andi_report_dossier)
# Debian's chromium (.ci/install-packages); without it the test below fails, naming the package.
find_program(ANDI_CHROMIUM chromium)
if(NOT ANDI_CHROMIUM)
  message(STATUS "andi: chromium not found: the browser test of andi report will fail (apt-get install chromium)")
endif()
# [itest->dsn~report-browser-check~1]
add_test(NAME "cli: andi report renders in headless chromium with every image loaded, and the check fails on a broken copy"
  COMMAND ${CMAKE_COMMAND} -DDOSSIER=${CMAKE_CURRENT_BINARY_DIR}/report/a -DCHROMIUM=${ANDI_CHROMIUM}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/report-browser -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_browser.cmake)
set_tests_properties("cli: andi report renders in headless chromium with every image loaded, and the check fails on a broken copy"
  PROPERTIES FIXTURES_REQUIRED andi_report_dossier TIMEOUT 300)

# The CMake package (req~cmake-package~1): `cmake --install` of this tree into a prefix of its
# own, then a consumer project outside the tree (tests/install/consumer/) configured with
# find_package(andi CONFIG REQUIRED) against it, built and run (tests/install/consumer_test.cmake).
# Not in the instrumented trees (sanitizers, libFuzzer counters, gcov): their library needs the
# instrumentation's runtime at link time, which a consumer does not link.
if(NOT ANDI_SANITIZE AND NOT ANDI_FUZZ AND NOT ANDI_COVERAGE)
  set(install_test "install: a consumer project finds the installed andi::andi, builds and runs")
  # With the Python module: it too, imported from the prefix alone (dsn~python-install~1).
  set(install_python)
  if(ANDI_PYTHON_MODULE)
    set(install_python -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_DIR=${ANDI_PYTHON_INSTALL_DIR}
                       -DCHECK_PYTHON=${CMAKE_CURRENT_SOURCE_DIR}/install/check_python_module.py)
  endif()
  # [itest->req~cmake-package~1]
  # [itest->dsn~python-install~1]
  add_test(NAME ${install_test}
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
            -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-test
            -DVERSION=${PROJECT_VERSION} "-DGENERATOR=${CMAKE_GENERATOR}" -DCXX=${CMAKE_CXX_COMPILER}
            "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}" ${install_python}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer_test.cmake)
  set_tests_properties(${install_test} PROPERTIES TIMEOUT 300)
else()
  message(STATUS "andi: an instrumented tree (sanitizers, fuzzing or coverage): the install test is not registered")
endif()

# The Python module (req~python-package~1, src/python/): pytest runs tests/python/ against the
# module in <build>/python/ (only where it is built, cmake/AndiDependencies.cmake); a failing
# test fails the ctest. No cache or bytecode is written into the source tree. ANDI_EXE is the
# command line, whose logs andi.run's must equal.
if(ANDI_PYTHON_MODULE)
  # [itest->req~python-package~1]
  add_test(NAME "python: pytest tests/python"
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties("python: pytest tests/python" PROPERTIES
    ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:andi_python>;PYTHONDONTWRITEBYTECODE=1;ANDI_EXE=$<TARGET_FILE:andi>"
    TIMEOUT 120)
endif()

# The command-line vocabulary (dsn~cli-vocabulary~1): every renamed option works in its new
# spelling without a warning, and its old spelling, kept for one release, gives the same result
# and exit code and prints one line on stderr naming the new one. In COMMAND, @OPTION@ stands for
# the spelling and @SPELLING@ for "new" or "old" (to keep the two runs' files apart); PRESENT
# lists files the command must write.
function(andi_renamed_option_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "NEW;OLD;EXIT;EXPECT" "PRESENT;COMMAND")
  foreach(spelling new old)
    if(spelling STREQUAL "new")
      set(option ${arg_NEW})
      set(expect "${arg_EXPECT}")
      set(reject "deprecated")
    else()
      set(option ${arg_OLD})
      set(warning "andi: warning: ${arg_OLD} is deprecated, use ${arg_NEW} \\(the old spelling goes in the next release\\)")
      set(expect "${arg_EXPECT}.*${warning}|${warning}.*${arg_EXPECT}")  # stdout, then stderr
      set(reject "deprecated.*deprecated")  # one line, not one per value
    endif()
    string(REPLACE ";" "|" command "$<TARGET_FILE:andi>;${arg_COMMAND}")
    string(REPLACE ";" "|" present "${arg_PRESENT}")
    foreach(var command present expect)
      string(REPLACE "@OPTION@" "${option}" ${var} "${${var}}")
      string(REPLACE "@SPELLING@" "${spelling}" ${var} "${${var}}")
    endforeach()
    add_test(NAME "cli: renamed option: ${name}, ${spelling} spelling ${option}"
      COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" -DEXPECT_EXIT=${arg_EXIT} "-DEXPECT_REGEX=${expect}"
              "-DREJECT_REGEX=${reject}" "-DEXPECT_PRESENT=${present}"
              -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_expect.cmake)
  endforeach()
endfunction()
set(renamed ${CMAKE_CURRENT_BINARY_DIR}/renamed-options)
file(MAKE_DIRECTORY ${renamed})
# [itest->dsn~cli-vocabulary~1]
andi_renamed_option_test("andi run, the simulated time in s" NEW --duration-s OLD --duration EXIT 0
  EXPECT "changed from the scenario's defaults \\(dsn~run-log-metadata~1\\): duration_s=0.5 s"
  COMMAND run wingrock @OPTION@ 0.5)
andi_renamed_option_test("andi run, a refused simulated time names the new spelling" NEW --duration-s OLD --duration EXIT 2
  EXPECT "--duration-s: Value nan is not a finite number in \\[0.01, 1000\\] s"
  COMMAND run wingrock @OPTION@ nan)
andi_renamed_option_test("andi run, the doublet's start in s" NEW --doublet-start-s OLD --doublet-start EXIT 0
  EXPECT "changed from the scenario's defaults [^\n]*sim1.doublet_start_s=0.2 s"
  COMMAND run sim1 --duration-s 0.5 @OPTION@ 0.2)
andi_renamed_option_test("andi run, the doublet's rate in deg/s" NEW --doublet-rate-deg-s OLD --doublet-rate EXIT 0
  EXPECT "changed from the scenario's defaults [^\n]*sim1.doublet_rate_deg_s=3 deg/s"
  COMMAND run sim1 --duration-s 0.5 @OPTION@ 3)
andi_renamed_option_test("andi run, the adaptation report's window in s" NEW --report-window-s OLD --report-window EXIT 0
  EXPECT "adaptation diagnosis of sim2 over \\[0.5, 1\\] s"
  COMMAND run sim2 --adaptation-report --duration-s 1 @OPTION@ 0.5,1)
andi_renamed_option_test("andi bounds, the end of the F-15 fit window in s" NEW --until-s OLD --until EXIT 0
  EXPECT "samples t = 0 \\.\\. 7\\.5 s"
  COMMAND bounds sim1 --ipopt-starts 0 @OPTION@ 7.5)
andi_renamed_option_test("andi bounds, the radius R of eq39" NEW --radius OLD --R EXIT 0
  EXPECT "R = 0\\.3, D: "
  COMMAND bounds first-order-exact-shl --runs 0 --rays 10 @OPTION@ 0.3)
# The report files' options with R = 0.3, where the report has no Ipopt search to run (0.04 s
# against 0.6 s in the release tree, 0.2 s against 7 s under ASan): what they check is the file.
andi_renamed_option_test("andi bounds, the JSON report file" NEW --out-json OLD --json EXIT 0
  EXPECT "# Theorem 1 on the first-order exact-SHL case" PRESENT ${renamed}/bounds-@SPELLING@.json
  COMMAND bounds first-order-exact-shl --runs 0 --rays 10 --radius 0.3 @OPTION@ ${renamed}/bounds-@SPELLING@.json)
andi_renamed_option_test("andi bounds, the Markdown report file" NEW --out-md OLD --md EXIT 0
  EXPECT "# Theorem 1 on the first-order exact-SHL case" PRESENT ${renamed}/bounds-@SPELLING@.md
  COMMAND bounds first-order-exact-shl --runs 0 --rays 10 --radius 0.3 @OPTION@ ${renamed}/bounds-@SPELLING@.md)
andi_renamed_option_test("andi trace, the folder of the matrix" NEW --out-dir OLD --out EXIT 0
  EXPECT "matrix: [^\n]*trace-@SPELLING@/trace-matrix.md" PRESENT ${renamed}/trace-@SPELLING@/trace-matrix.json
  COMMAND trace --root ${fixtures}/clean --no-index @OPTION@ ${renamed}/trace-@SPELLING@)
# The dossier itself is written with --out-dir by the tests above; here its folder reaches the
# command in either spelling (a file in its place is refused, exit 2 either way).
andi_renamed_option_test("andi report, the folder of the dossier" NEW --out-dir OLD --out EXIT 2
  EXPECT "report: --out-dir '[^']*CMakeLists.txt' is not a folder"
  COMMAND report @OPTION@ ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
andi_renamed_option_test("andi golden bless, the time up to which a scenario is checked" NEW --check-until-s OLD --check-until
  EXIT 2 EXPECT "golden bless wingrock: check_until_s 1000(\\.0)? s is after the end of the run"
  COMMAND golden bless wingrock --golden-dir ${renamed}/golden-@SPELLING@ @OPTION@ 1000)
