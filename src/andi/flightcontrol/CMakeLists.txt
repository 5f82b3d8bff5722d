target_sources(andi_lib PRIVATE effector_vector.cpp)
target_sources(andi_lib PRIVATE allocation.cpp thrust_vector_scheduling.cpp effective_control.cpp)
