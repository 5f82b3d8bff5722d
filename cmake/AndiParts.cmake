# The library's parts (dsn~library-parts~1): one object library per folder of src/andi/ (the
# aircraft folder as two, its model and its truth), with the parts it uses named in
# target_link_libraries, and a build step per part that fails the build when one of its files
# includes a header of a part it does not name. Each part's objects go into andi_lib, the
# umbrella that the command line, the tests, the Python module and the installed package link.
# The item's [impl] tag is in src/CMakeLists.txt, where these functions are used (andi trace reads
# src/, tests/, proofs_checks/ and golden/).

# andi_part(<name> SOURCES <file.cpp>... [HEADERS <file.hpp>...] [PUBLIC <dep>...] [PRIVATE <dep>...])
#   Defines the object library andi_<name> in the calling folder. HEADERS: the part's own
#   headers (default: every .hpp of the folder). PUBLIC: what the part's headers include; PRIVATE:
#   what only its sources include. A dep is another part's name, or an imported target (A::B).
function(andi_part name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;HEADERS;PUBLIC;PRIVATE")
  if(NOT DEFINED arg_HEADERS)
    file(GLOB arg_HEADERS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
  endif()
  set(target andi_${name})
  add_library(${target} OBJECT ${arg_SOURCES})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_compile_features(${target} PUBLIC cxx_std_20)
  foreach(scope PUBLIC PRIVATE)
    set(libraries)
    set(${scope}_parts)
    foreach(dep ${arg_${scope}})
      if(dep MATCHES "::")
        list(APPEND libraries ${dep})
      else()
        list(APPEND libraries andi_${dep})
        list(APPEND ${scope}_parts ${dep})
      endif()
    endforeach()
    target_link_libraries(${target} ${scope} ${libraries})
  endforeach()
  target_link_libraries(${target} PRIVATE andi_warnings)
  target_sources(andi_lib PRIVATE $<TARGET_OBJECTS:${target}>)

  # What the include check of andi_check_part_includes() needs: the part's sources and headers,
  # its headers by their include names (andi/<folder>/<file>.hpp) and the parts it names.
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  set(sources ${arg_SOURCES})
  list(TRANSFORM sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  set(headers ${arg_HEADERS})
  list(TRANSFORM headers PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  set(include_names ${arg_HEADERS})
  list(TRANSFORM include_names PREPEND ${folder}/)
  set_property(GLOBAL APPEND PROPERTY ANDI_PARTS ${name})
  set_property(GLOBAL PROPERTY ANDI_PART_${name}_SOURCES ${sources})
  set_property(GLOBAL PROPERTY ANDI_PART_${name}_HEADER_FILES ${headers})
  set_property(GLOBAL PROPERTY ANDI_PART_${name}_HEADERS ${include_names})
  set_property(GLOBAL PROPERTY ANDI_PART_${name}_PUBLIC ${PUBLIC_parts})
  set_property(GLOBAL PROPERTY ANDI_PART_${name}_PRIVATE ${PRIVATE_parts})
  set_property(GLOBAL PROPERTY ANDI_PART_${name}_LIST ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
endfunction()

# After every part is defined: for each part, a file listing the headers its headers may include
# (its own and those of its PUBLIC parts) and those its sources may include (also those of its
# PRIVATE parts), and a build step, run before the part compiles and again whenever one of its
# files changes, that checks every include of its files against those lists
# (cmake/check_part_includes.cmake). A part that names an unknown part stops the configure step.
function(andi_check_part_includes)
  get_property(all_parts GLOBAL PROPERTY ANDI_PARTS)
  set(check_script ${PROJECT_SOURCE_DIR}/cmake/check_part_includes.cmake)
  foreach(part ${all_parts})
    get_property(part_list GLOBAL PROPERTY ANDI_PART_${part}_LIST)
    get_property(sources GLOBAL PROPERTY ANDI_PART_${part}_SOURCES)
    get_property(headers GLOBAL PROPERTY ANDI_PART_${part}_HEADER_FILES)
    get_property(for_headers GLOBAL PROPERTY ANDI_PART_${part}_HEADERS)
    set(for_sources ${for_headers})
    set(uses)
    foreach(scope PUBLIC PRIVATE)
      get_property(scope_parts GLOBAL PROPERTY ANDI_PART_${part}_${scope})
      foreach(used ${scope_parts})
        if(NOT used IN_LIST all_parts)
          message(FATAL_ERROR "andi: the part ${part} (${part_list}) names the part ${used}, which does not exist")
        endif()
        get_property(used_headers GLOBAL PROPERTY ANDI_PART_${used}_HEADERS)
        list(APPEND for_sources ${used_headers})
        if(scope STREQUAL "PUBLIC")
          list(APPEND for_headers ${used_headers})
        endif()
        list(APPEND uses "${used} (${scope})")
      endforeach()
    endforeach()
    set(rules ${PROJECT_BINARY_DIR}/part-includes/${part}.cmake)
    file(CONFIGURE OUTPUT ${rules} CONTENT
"set(PART ${part})
set(PART_LIST \"${part_list}\")
set(PART_USES \"${uses}\")
set(PART_SOURCES \"${sources}\")
set(PART_HEADERS \"${headers}\")
set(ALLOWED_IN_SOURCES \"${for_sources}\")
set(ALLOWED_IN_HEADERS \"${for_headers}\")
")
    set(stamp ${PROJECT_BINARY_DIR}/part-includes/${part}.checked)
    add_custom_command(OUTPUT ${stamp}
      COMMAND ${CMAKE_COMMAND} -DRULES=${rules} -DSTAMP=${stamp} -P ${check_script}
      DEPENDS ${sources} ${headers} ${rules} ${check_script}
      COMMENT "andi: the includes of the part ${part} (dsn~library-parts~1)" VERBATIM)
    add_custom_target(andi_${part}_includes DEPENDS ${stamp})
    add_dependencies(andi_${part} andi_${part}_includes)
  endforeach()
endfunction()
