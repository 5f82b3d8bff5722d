target_sources(andi_lib PRIVATE effector_vector.cpp actuator_estimator.cpp hedge.cpp)
