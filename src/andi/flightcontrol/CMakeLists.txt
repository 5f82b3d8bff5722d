# The F-15 controller behind the wall between truth and model (dsn~truth-model-wall~1): compiled
# with ANDI_CONTROLLER_SIDE, so that an include of a truth header of aircraft/ (one that includes
# aircraft/truth_side.hpp) fails to build here, whatever path it takes; the include check of
# dsn~library-parts~1 refuses it as well, since the part does not use aircraft_truth.
# [impl->dsn~truth-model-wall~1]
file(GLOB controller_sources RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
andi_part(flightcontrol SOURCES ${controller_sources} PUBLIC aircraft_model core design nn)
target_compile_definitions(andi_flightcontrol PRIVATE ANDI_CONTROLLER_SIDE)
