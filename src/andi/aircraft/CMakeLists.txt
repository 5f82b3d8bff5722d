target_sources(andi_lib PRIVATE atmosphere.cpp f15_aero_coefficients.cpp f15_aero.cpp f15_effectors.cpp f15_actuators.cpp f15_propulsion.cpp f15_truth_aero.cpp rigid_body.cpp f15_plant.cpp f15_trim.cpp f15_controller_inputs.cpp)
# dsn~truth-model-wall~1: the headers of the truth model, each of which includes truth_side.hpp;
# every other header of this folder is a shared fact that the controller (flightcontrol/) may
# include. tests/build/ checks both halves against the controller's compile flags.
# [impl->dsn~truth-model-wall~1]
set(truth_headers f15_plant.hpp f15_trim.hpp f15_truth_aero.hpp f15_controller_inputs.hpp truth_side.hpp)
foreach(header ${truth_headers})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${header})
    message(FATAL_ERROR "andi: the truth header ${header} of dsn~truth-model-wall~1 is not in ${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
endforeach()
set_property(GLOBAL PROPERTY ANDI_TRUTH_HEADERS ${truth_headers})
