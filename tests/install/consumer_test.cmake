# req~cmake-package~1: installs the build tree into a fresh prefix, checks what it holds, then
# configures, builds and runs tests/install/consumer/ against it (find_package(andi CONFIG)).
#   -DBUILD=build tree -DLIBDIR=its CMAKE_INSTALL_LIBDIR -DCONSUMER=consumer source
#   -DWORK=scratch folder (emptied first) -DVERSION=the project's version
#   -DGENERATOR=CMake generator -DCXX=C++ compiler [-DLAUNCHER=compiler launcher]
#   [-DPYTHON=interpreter -DPYTHON_DIR=the module's folder under the prefix -DCHECK_PYTHON=script]:
#   the installed Python module too (dsn~python-install~1)
set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})

# Runs a step; on a non-zero exit, fails naming the step and showing its output.
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})

# What the prefix must hold, and nothing of the tests in bin/ or lib/.
foreach(file ${LIBDIR}/libandi_lib.a include/andi/linalg/lyapunov.hpp include/andi/core/error.hpp
             bin/andi ${LIBDIR}/cmake/andi/andiConfig.cmake
             ${LIBDIR}/cmake/andi/andiConfigVersion.cmake ${LIBDIR}/cmake/andi/andiTargets.cmake)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "the install tree ${prefix} has no ${file}")
  endif()
endforeach()
file(GLOB installed_programs RELATIVE ${prefix}/bin ${prefix}/bin/*)
if(NOT installed_programs STREQUAL "andi")
  message(FATAL_ERROR "bin/ of the install tree holds '${installed_programs}', expected only 'andi'")
endif()
file(GLOB_RECURSE installed_sources RELATIVE ${prefix} ${prefix}/*.cpp)
if(installed_sources)
  message(FATAL_ERROR "the install tree holds sources: ${installed_sources}")
endif()
# The installed command runs and is this version.
step("the installed andi --version" ${prefix}/bin/andi --version)
string(STRIP "${step_output}" printed)
if(NOT printed STREQUAL "andi ${VERSION}")
  message(FATAL_ERROR "the installed andi --version printed '${printed}', expected 'andi ${VERSION}'")
endif()

# The Python module from the prefix alone, with the vectors installed beside it.
if(PYTHON)
  file(GLOB modules ${prefix}/${PYTHON_DIR}/andi*.so)
  if(NOT modules)
    message(FATAL_ERROR "the install tree ${prefix} has no Python module andi*.so in ${PYTHON_DIR}")
  endif()
  if(NOT EXISTS ${prefix}/share/andi/vectors/eq14.json)
    message(FATAL_ERROR "the install tree ${prefix} has no share/andi/vectors/eq14.json")
  endif()
  step("the installed Python module" ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_DIR} PYTHONDONTWRITEBYTECODE=1
       ${PYTHON} ${CHECK_PYTHON} ${prefix})
  message(STATUS "${step_output}")
endif()

set(launcher)
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
step("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER} -B ${WORK}/consumer -G ${GENERATOR}
     -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} ${launcher} -DCMAKE_PREFIX_PATH=${prefix}
     -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
# The package found must be the one just installed, not another on the machine.
string(REGEX MATCH "andi [0-9.]+ from [^\n]*" found "${step_output}")
string(FIND "${found}" " from ${prefix}/" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the consumer found '${found}', not the package installed in ${prefix}:\n${step_output}")
endif()
step("building the consumer" ${CMAKE_COMMAND} --build ${WORK}/consumer)
step("running the consumer" ${WORK}/consumer/consumer)
message(STATUS "${found}; the consumer printed: ${step_output}")
