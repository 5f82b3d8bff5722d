# The include check of one library part (dsn~library-parts~1), run by the build before the part
# compiles (cmake/AndiParts.cmake) and by the tests of tests/build/ on probe files.
#   -DRULES=file     sets PART, PART_LIST, PART_USES, PART_SOURCES, PART_HEADERS and the include
#                    names (andi/<folder>/<file>.hpp) its files may include: ALLOWED_IN_SOURCES
#                    (its own headers and those of every part it uses) and ALLOWED_IN_HEADERS
#                    (its own and those of the parts it uses PUBLIC)
#   -DSOURCES=f|f    optional: check these files as the part's sources instead of its own (probes)
#   -DHEADERS=f|f    optional: likewise, as the part's headers
#   -DSTAMP=file     optional: touched when every include is allowed
# Every include of the library's own headers must name an allowed header by its full name
# ("andi/..." or <andi/...>); a quoted include of anything else (a path relative to the file)
# is refused too, since it would reach past the check.
cmake_minimum_required(VERSION 3.25)
include(${RULES})
foreach(kind SOURCES HEADERS)
  if(DEFINED ${kind})
    string(REPLACE "|" ";" PART_${kind} "${${kind}}")
  endif()
endforeach()
set(refused)
foreach(kind SOURCES HEADERS)
  foreach(file ${PART_${kind}})
    file(STRINGS ${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
    foreach(line ${includes})
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*([<\"])([^>\"]*)[>\"].*$" "\\1\\2" target "${line}")
      string(SUBSTRING "${target}" 0 1 delimiter)
      string(SUBSTRING "${target}" 1 -1 header)
      if(header MATCHES "^andi/")
        if(NOT header IN_LIST ALLOWED_IN_${kind})
          list(APPEND refused "  ${file}: ${header}")
        endif()
      elseif(delimiter STREQUAL "\"")
        list(APPEND refused "  ${file}: \"${header}\" (not a library header's full name andi/...)")
      endif()
    endforeach()
  endforeach()
endforeach()
if(refused)
  list(JOIN refused "\n" refused_text)
  list(JOIN PART_USES ", " uses_text)
  if(NOT uses_text)
    set(uses_text "no other part")
  endif()
  message(FATAL_ERROR
    "andi: dsn~library-parts~1: the part ${PART} includes what it may not\n${refused_text}\n"
    "The part uses ${uses_text}; its headers may include those of its PUBLIC parts, its sources "
    "those of all its parts. If the dependency is meant, name the part in andi_part(${PART} ...) in "
    "${PART_LIST} (PUBLIC when a header of the part includes it, PRIVATE when only a source does); "
    "the parts stay acyclic.")
endif()
if(DEFINED STAMP)
  file(TOUCH ${STAMP})
endif()
