# The F-15 controller behind the wall between truth and model (dsn~truth-model-wall~1): its own
# object library, compiled with ANDI_CONTROLLER_SIDE, so that an include of a truth header of
# aircraft/ (one that includes aircraft/truth_side.hpp) fails to build here. Every .cpp of this
# folder is in it; its objects go into andi_lib (src/CMakeLists.txt), so the installed library
# and its consumers are unchanged.
# [impl->dsn~truth-model-wall~1]
add_library(andi_controller_side INTERFACE)
target_compile_definitions(andi_controller_side INTERFACE ANDI_CONTROLLER_SIDE)
file(GLOB controller_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(andi_flightcontrol OBJECT ${controller_sources})
target_include_directories(andi_flightcontrol PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_features(andi_flightcontrol PRIVATE cxx_std_20)
target_link_libraries(andi_flightcontrol PRIVATE andi_controller_side Eigen3::Eigen andi_warnings)
target_sources(andi_lib PRIVATE $<TARGET_OBJECTS:andi_flightcontrol>)
