target_sources(andi_tests PRIVATE test_fp_traps.cpp)
