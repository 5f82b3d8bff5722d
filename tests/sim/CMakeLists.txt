target_sources(andi_tests PRIVATE test_csv_log.cpp test_wing_rock_run.cpp test_f15_run.cpp test_log_schema.cpp test_f15_log_schema.cpp test_f15_summary.cpp test_run_metrics.cpp
  test_scenarios.cpp test_figures.cpp test_bounds_case.cpp test_claims.cpp test_f15_bounds.cpp test_adaptation_diagnosis.cpp test_parameters.cpp test_sweep.cpp test_first_order_bounds.cpp
  test_run_metadata.cpp test_golden_check.cpp test_report_document.cpp)
# The F-15 log header for the `andi plot` CLI test, kept equal to the logger's by test_f15_run.cpp.
target_compile_definitions(andi_tests PRIVATE ANDI_F15_LOG_HEADER="${CMAKE_CURRENT_SOURCE_DIR}/f15_log_header.csv")
# A small sweep output with a departed and a failed case, for the heat-map test of test_sweep.cpp.
target_compile_definitions(andi_tests PRIVATE ANDI_SWEEP_PLOT_CSV="${CMAKE_CURRENT_SOURCE_DIR}/sweep-plot.csv")

# The heap allocations of the control frame and of the plant step (dsn~frame-no-heap~1): a test
# binary of its own, since tests/support/counting_malloc.cpp replaces malloc for the whole process.
# Not in the sanitizer tree, whose runtime replaces malloc itself.
if(NOT ANDI_SANITIZE)
  add_executable(andi_heap_tests test_frame_heap.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_malloc.cpp)
  set_target_properties(andi_heap_tests PROPERTIES UNITY_BUILD OFF)
  target_include_directories(andi_heap_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(andi_heap_tests PRIVATE andi_catch_main andi::lib andi_warnings)
  catch_discover_tests(andi_heap_tests TEST_PREFIX "heap/" EXTRA_ARGS --warn NoTests)
endif()
