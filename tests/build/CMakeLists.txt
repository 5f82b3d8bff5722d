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

# The library's parts as a build fact (dsn~library-parts~1): the include check that the build runs
# before each part compiles, applied to probe files with the part's own rules. For every part, a
# source that includes a header of a part it does not use is refused; for the part nn, a source
# may include a header of its PRIVATE part linalg and a header may not; a path relative to the
# file is refused; and the controller may not include a truth header (the second guard of
# dsn~truth-model-wall~1, beside the #error above).
function(andi_part_probe name part kind include expect)
  string(MAKE_C_IDENTIFIER "${name}" work)
  add_test(NAME "parts: ${name}"
    COMMAND ${CMAKE_COMMAND} -DRULES=${PROJECT_BINARY_DIR}/part-includes/${part}.cmake
            -DCHECK=${PROJECT_SOURCE_DIR}/cmake/check_part_includes.cmake -DKIND=${kind} -DINCLUDE=${include}
            -DEXPECT=${expect} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/parts/${work}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/part_probe.cmake)
endfunction()
get_property(andi_parts GLOBAL PROPERTY ANDI_PARTS)
# [itest->dsn~library-parts~1]
foreach(part ${andi_parts})
  get_property(public_parts GLOBAL PROPERTY ANDI_PART_${part}_PUBLIC)
  get_property(private_parts GLOBAL PROPERTY ANDI_PART_${part}_PRIVATE)
  set(unused ${andi_parts})
  list(REMOVE_ITEM unused ${part} ${public_parts} ${private_parts})
  list(SORT unused)
  if(unused)
    list(GET unused 0 other)
    get_property(other_headers GLOBAL PROPERTY ANDI_PART_${other}_HEADERS)
    list(GET other_headers 0 other_header)
    andi_part_probe("a source of ${part} may not include ${other_header}, of the part ${other} it does not use"
      ${part} SOURCES ${other_header} refused)
  endif()
endforeach()
andi_part_probe("a source of nn may include andi/linalg/lyapunov.hpp, of its PRIVATE part linalg"
  nn SOURCES andi/linalg/lyapunov.hpp allowed)
andi_part_probe("a header of nn may not include andi/linalg/lyapunov.hpp, of its PRIVATE part linalg"
  nn HEADERS andi/linalg/lyapunov.hpp refused)
andi_part_probe("a header of nn may include andi/core/error.hpp, of its PUBLIC part core"
  nn HEADERS andi/core/error.hpp allowed)
andi_part_probe("a source of nn may not include a header by a relative path" nn SOURCES ../linalg/lyapunov.hpp refused)
andi_part_probe("a source of flightcontrol may not include the truth header andi/aircraft/f15_plant.hpp"
  flightcontrol SOURCES andi/aircraft/f15_plant.hpp refused)
