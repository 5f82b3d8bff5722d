# andi golden bless writes the approved log and its metadata as one set (req~core-atomic-write~1):
# when the metadata's temporary cannot be written (a link to /dev/full, where every write fails),
# neither file appears and no temporary is left.
#   -DANDI=path/to/andi  -DWORK=folder (emptied first)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(CREATE_LINK /dev/full "${WORK}/wingrock.json.tmp" SYMBOLIC)
execute_process(COMMAND "${ANDI}" golden bless wingrock --golden-dir "${WORK}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit code 2, got ${rc}\n${all}")
endif()
if(NOT all MATCHES "error while writing file '[^']*wingrock.json.tmp'")
  message(FATAL_ERROR "the message does not name the metadata's temporary\n${all}")
endif()
foreach(name wingrock.approved.csv wingrock.json wingrock.approved.csv.tmp wingrock.json.tmp)
  if(EXISTS "${WORK}/${name}" OR IS_SYMLINK "${WORK}/${name}")
    message(FATAL_ERROR "'${name}' exists after the failed bless (a partial set)\n${all}")
  endif()
endforeach()
message(STATUS "exit 2, nothing written\n${all}")
