target_sources(andi_tests PRIVATE test_effector_vector.cpp test_measurements.cpp test_onboard_model.cpp
                                  test_stage_inversion.cpp)
