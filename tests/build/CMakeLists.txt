target_sources(andi_tests PRIVATE test_ipopt_link.cpp)

# The wall between truth and model as a build fact (dsn~truth-model-wall~1): probe translation
# units compiled with the controller's own include paths and definitions (those of the target
# andi_flightcontrol, written at generate time). Each truth header of aircraft/ must stop the
# compile with the wall's message; every other header of aircraft/ must compile; and real
# controller code, onboard_model.cpp, compiles as it is and fails with the include it had
# before the wall (aircraft/f15_plant.hpp, for PlantConfig).
set(controller_flags ${CMAKE_CURRENT_BINARY_DIR}/controller_flags.cmake)
file(GENERATE OUTPUT ${controller_flags} CONTENT
"set(CONTROLLER_INCLUDES \"$<TARGET_PROPERTY:andi_flightcontrol,INCLUDE_DIRECTORIES>\")
set(CONTROLLER_DEFINES \"$<TARGET_PROPERTY:andi_flightcontrol,COMPILE_DEFINITIONS>\")
")
function(andi_controller_probe name expect headers)
  string(MAKE_C_IDENTIFIER "${name}" work)
  add_test(NAME "wall: ${name}"
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DFLAGS=${controller_flags} "-DHEADERS=${headers}"
            -DEXPECT=${expect} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/wall/${work} ${ARGN}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/controller_probe.cmake)
endfunction()
set(aircraft_dir ${PROJECT_SOURCE_DIR}/src/andi/aircraft)
get_property(truth_headers GLOBAL PROPERTY ANDI_TRUTH_HEADERS)
file(GLOB aircraft_headers RELATIVE ${aircraft_dir} CONFIGURE_DEPENDS ${aircraft_dir}/*.hpp)
set(shared_headers ${aircraft_headers})
list(REMOVE_ITEM shared_headers ${truth_headers})
list(TRANSFORM shared_headers PREPEND andi/aircraft/)
string(REPLACE ";" "|" shared_headers "${shared_headers}")
# [itest->dsn~truth-model-wall~1]
foreach(header ${truth_headers})
  andi_controller_probe("controller code cannot include the truth header aircraft/${header}" fail andi/aircraft/${header})
endforeach()
andi_controller_probe("controller code may include every shared header of aircraft/" compile "${shared_headers}")
set(onboard_model ${PROJECT_SOURCE_DIR}/src/andi/flightcontrol/onboard_model.cpp)
andi_controller_probe("flightcontrol/onboard_model.cpp compiles behind the wall" compile "" -DSOURCE=${onboard_model})
andi_controller_probe("flightcontrol/onboard_model.cpp with its old include of aircraft/f15_plant.hpp fails to build"
  fail andi/aircraft/f15_plant.hpp -DSOURCE=${onboard_model})
