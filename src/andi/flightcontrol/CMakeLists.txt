target_sources(andi_lib PRIVATE effector_vector.cpp measurements.cpp onboard_model.cpp stage_inversion.cpp)
