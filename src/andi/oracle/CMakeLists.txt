andi_part(oracle
  SOURCES
  trajectory_compare.cpp
  frame_stages.cpp
  eval_registry.cpp
  eval_items.cpp
  eval_items_network.cpp
  eval_items_design.cpp
  eval_items_stability.cpp
  eval_items_aircraft.cpp
  eval_items_flightcontrol.cpp
  conformance.cpp
  golden.cpp
  PUBLIC core design nn
  PRIVATE aircraft_model flightcontrol linalg stability)
