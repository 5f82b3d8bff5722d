target_sources(andi_lib PRIVATE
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
)
