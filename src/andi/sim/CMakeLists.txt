andi_part(sim
  SOURCES csv_log.cpp wing_rock_run.cpp f15_run.cpp f15_log_schema.cpp f15_summary.cpp run_metrics.cpp scenarios.cpp
          bounds_case.cpp f15_bounds.cpp figures.cpp claims.cpp adaptation_diagnosis.cpp parameters.cpp sweep.cpp
          first_order_bounds.cpp golden_check.cpp run_metadata.cpp report_document.cpp
  PUBLIC aircraft_model aircraft_truth benchmark controller core design flightcontrol nn oracle stability
  PRIVATE ndi)
