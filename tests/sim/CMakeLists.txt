target_sources(andi_tests PRIVATE test_csv_log.cpp test_wing_rock_run.cpp test_bounds_case.cpp)
