target_sources(andi_tests PRIVATE test_adaptive_loop.cpp test_output_structure.cpp test_reference_model.cpp test_control_law.cpp
  test_observer.cpp test_f15_channels.cpp)
