target_sources(andi_tests PRIVATE test_csv_log.cpp test_output_feedback_controller.cpp test_wing_rock_run.cpp test_f15_run.cpp
  test_scenarios.cpp test_figures.cpp test_bounds_case.cpp test_claims.cpp test_f15_bounds.cpp test_adaptation_diagnosis.cpp test_parameters.cpp test_sweep.cpp test_first_order_bounds.cpp
  test_run_metadata.cpp test_golden_check.cpp)
# The F-15 log header shared by test_figures.cpp and the `andi plot` CLI test.
target_compile_definitions(andi_tests PRIVATE ANDI_F15_LOG_HEADER="${CMAKE_CURRENT_SOURCE_DIR}/f15_log_header.csv")
# A small sweep output with a departed and a failed case, for the heat-map test of test_sweep.cpp.
target_compile_definitions(andi_tests PRIVATE ANDI_SWEEP_PLOT_CSV="${CMAKE_CURRENT_SOURCE_DIR}/sweep-plot.csv")
