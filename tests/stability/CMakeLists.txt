target_sources(andi_tests PRIVATE test_worst_case.cpp test_theorem1.cpp test_design_search.cpp test_assumptions.cpp test_nlp.cpp test_direct_bound.cpp)
