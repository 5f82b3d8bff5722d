# The library: one object library per part of the paper, one folder of andi/ each (aircraft/ as
# two, its model and its truth), each naming the parts it uses (dsn~library-parts~1,
# cmake/AndiParts.cmake); the build checks every part's includes against those names. The
# folders' CMakeLists.txt define the parts (every folder of andi/ that has one is included, in
# sorted order). andi_lib is the umbrella: a static library of every part's objects, which the
# command line, the tests, the Python module and the installed package link; it sees all of src/.
include(GNUInstallDirs)
# [impl->dsn~library-parts~1]
include(${PROJECT_SOURCE_DIR}/cmake/AndiParts.cmake)
add_library(andi_lib STATIC)
add_library(andi::lib ALIAS andi_lib)
# Installed, the headers are under include/andi/ (req~cmake-package~1); the headers need C++20.
target_include_directories(andi_lib PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(andi_lib PUBLIC cxx_std_20)
# The headers include Eigen and nlohmann/json (PUBLIC); Ipopt only the sources (PRIVATE, but a
# static library's consumers link it too).
target_link_libraries(andi_lib PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE PkgConfig::IPOPT)
file(GLOB part_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS andi/*/CMakeLists.txt)
list(SORT part_lists)
foreach(part_list ${part_lists})
  get_filename_component(part ${part_list} DIRECTORY)
  add_subdirectory(${part})
endforeach()
andi_check_part_includes()
# The targets that compile the library's sources, which the instrumented trees' options reach.
get_property(andi_part_names GLOBAL PROPERTY ANDI_PARTS)
list(TRANSFORM andi_part_names PREPEND andi_ OUTPUT_VARIABLE andi_library_parts)

# With ANDI_FUZZ (CMakeLists.txt, dsn~fuzz-targets~1): libFuzzer's edge counters in the whole
# library, and on the readers of untrusted input, which the fuzz targets exercise, its comparison
# tracing as well (-fsanitize=fuzzer-no-link adds a call at every integer comparison and indirect
# call; on the numerical code it doubled the run time and made the sanitizer tests 4 times
# slower). Their own compile options keep those four files out of the unity batches in that tree.
if(ANDI_FUZZ)
  foreach(part ${andi_library_parts})
    target_compile_options(${part} PRIVATE -fsanitize-coverage=inline-8bit-counters,pc-table)
  endforeach()
  # (Source properties belong to the folder of the target that compiles the file.)
  set_source_files_properties(andi/core/json_text.cpp andi/core/text_file.cpp TARGET_DIRECTORY andi_core
                              PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
  set_source_files_properties(andi/oracle/eval_registry.cpp andi/oracle/trajectory_compare.cpp TARGET_DIRECTORY
                              andi_oracle PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()
# With ANDI_COVERAGE (dsn~coverage-build~1): -Og (after the configuration's -O3, so it wins) and
# gcov's counters, updated atomically (the sweeps run threads); none in Eigen's own functions, which
# the report does not measure and whose copies in the library are the ones the tests run
# (dsn~test-optimization~1, dsn~coverage-build~1).
set(andi_coverage_options -Og --coverage -fprofile-update=atomic -fprofile-exclude-files=^/usr/include/eigen3/)
if(ANDI_COVERAGE)
  foreach(part ${andi_library_parts})
    target_compile_options(${part} PRIVATE ${andi_coverage_options})
  endforeach()
endif()

# The command line.
add_executable(andi
  cli/main.cpp
  cli/trace_command.cpp
  cli/list_command.cpp
  cli/run_command.cpp
  cli/golden_command.cpp
  cli/compare_command.cpp
  cli/bounds_command.cpp
  cli/trim_command.cpp
  cli/eval_command.cpp
  cli/conform_command.cpp
  cli/plot_command.cpp
  cli/claims_command.cpp
  cli/sweep_command.cpp
  cli/report_command.cpp
  cli/gnuplot.cpp
)
target_compile_definitions(andi PRIVATE ANDI_VERSION="${PROJECT_VERSION}")
target_link_libraries(andi PRIVATE andi::lib CLI11::CLI11 andi_warnings)
set_target_properties(andi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
if(ANDI_COVERAGE)
  target_compile_options(andi PRIVATE ${andi_coverage_options})
endif()

# The CMake package (req~cmake-package~1): `cmake --install` puts the static library, its headers
# (the andi/... layout of this folder) and the command line under the prefix, and exports the
# library as andi::andi for find_package(andi CONFIG); andiConfig.cmake finds its dependencies
# again. The tests, proof checks, benchmarks and fuzz targets are not installed.
# [impl->req~cmake-package~1]
set_target_properties(andi_lib PROPERTIES EXPORT_NAME andi)
install(TARGETS andi_lib EXPORT andiTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY andi/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/andi FILES_MATCHING PATTERN "*.hpp")
install(TARGETS andi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(andi_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/andi)
install(EXPORT andiTargets NAMESPACE andi:: DESTINATION ${andi_package_dir})
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/andiConfig.cmake.in
  ${PROJECT_BINARY_DIR}/andiConfig.cmake INSTALL_DESTINATION ${andi_package_dir})
# 0.x: a new minor version may change the interface, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/andiConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/andiConfig.cmake ${PROJECT_BINARY_DIR}/andiConfigVersion.cmake
  DESTINATION ${andi_package_dir})

# The Python module (req~python-package~1, python/CMakeLists.txt): it links the static library
# into a shared object, so the library is compiled position-independent.
if(ANDI_PYTHON_MODULE)
  set_target_properties(${andi_library_parts} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_subdirectory(python)
endif()
