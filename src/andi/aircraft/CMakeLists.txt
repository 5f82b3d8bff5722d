# Two parts (dsn~library-parts~1, dsn~truth-model-wall~1). The truth, the simulated aircraft's
# own model, which the controller must not know: these headers, each of which includes
# truth_side.hpp, and their sources. The model, every other header of this folder: the shared
# facts that the controller (flightcontrol/) may include. tests/build/ checks both halves
# against the controller's compile flags.
# [impl->dsn~truth-model-wall~1]
set(truth_headers f15_plant.hpp f15_trim.hpp f15_truth_aero.hpp f15_controller_inputs.hpp truth_side.hpp)
foreach(header ${truth_headers})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${header})
    message(FATAL_ERROR "andi: the truth header ${header} of dsn~truth-model-wall~1 is not in ${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
endforeach()
set_property(GLOBAL PROPERTY ANDI_TRUTH_HEADERS ${truth_headers})
file(GLOB model_headers RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
list(REMOVE_ITEM model_headers ${truth_headers})

andi_part(aircraft_model
  SOURCES atmosphere.cpp f15_aero_coefficients.cpp f15_aero.cpp f15_effectors.cpp f15_actuators.cpp f15_propulsion.cpp
          rigid_body.cpp
  HEADERS ${model_headers}
  PUBLIC core)
andi_part(aircraft_truth
  SOURCES f15_truth_aero.cpp f15_plant.cpp f15_trim.cpp f15_controller_inputs.cpp
  HEADERS ${truth_headers}
  PUBLIC aircraft_model core flightcontrol PRIVATE linalg)
