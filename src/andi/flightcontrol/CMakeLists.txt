target_sources(andi_lib PRIVATE effector_vector.cpp f15_adaptation.cpp actuator_estimator.cpp hedge.cpp measurements.cpp
  onboard_model.cpp stage_inversion.cpp allocation.cpp thrust_vector_scheduling.cpp effective_control.cpp
  paper_forms.cpp f15_controller.cpp)
