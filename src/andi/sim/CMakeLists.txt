target_sources(andi_lib PRIVATE csv_log.cpp output_feedback_controller.cpp wing_rock_run.cpp f15_run.cpp run_metrics.cpp scenarios.cpp bounds_case.cpp f15_bounds.cpp
  figures.cpp claims.cpp adaptation_diagnosis.cpp parameters.cpp sweep.cpp first_order_bounds.cpp golden_check.cpp
  run_metadata.cpp report_document.cpp)
