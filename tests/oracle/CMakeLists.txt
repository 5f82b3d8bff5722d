target_sources(andi_tests PRIVATE
  test_trajectory_compare.cpp
  test_frame_stages.cpp
  test_eval_registry.cpp
  test_eval_items.cpp
  test_conformance.cpp
  test_golden.cpp
)
target_compile_definitions(andi_tests PRIVATE ANDI_GOLDEN_VECTORS="${PROJECT_SOURCE_DIR}/golden/vectors")
