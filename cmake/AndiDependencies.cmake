# Every dependency comes from a Debian 12 package. A missing one stops the configure step
# with one line naming the package to install (.ci/install-packages installs them all).

function(andi_missing what debian_package)
  message(FATAL_ERROR
    "andi: ${what} not found: install the Debian package ${debian_package} "
    "(apt-get install ${debian_package}, or run .ci/install-packages as root)")
endfunction()

find_package(Eigen3 3.4 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  andi_missing("Eigen 3.4" libeigen3-dev)
endif()

find_package(nlohmann_json 3 QUIET)
if(NOT nlohmann_json_FOUND)
  andi_missing("nlohmann-json" nlohmann-json3-dev)
endif()

find_package(CLI11 QUIET)
if(NOT CLI11_FOUND)
  andi_missing("CLI11" libcli11-dev)
endif()

find_package(PkgConfig QUIET)
if(NOT PkgConfig_FOUND)
  andi_missing("pkg-config" pkg-config)
endif()
# Ipopt 3.11.9: headers under coin/, and its cflags carry -DHAVE_CSTDDEF, which the
# imported target passes to every file that links it.
pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
if(NOT IPOPT_FOUND)
  andi_missing("Ipopt (pkg-config module ipopt)" coinor-libipopt-dev)
endif()

if(ANDI_BUILD_TESTS)
  find_package(Catch2 2 QUIET)
  if(NOT Catch2_FOUND)
    andi_missing("Catch2 v2" catch2)
  endif()
  find_package(rapidcheck QUIET)
  if(NOT rapidcheck_FOUND)
    andi_missing("RapidCheck" librapidcheck-dev)
  endif()
  find_package(benchmark QUIET)
  if(NOT benchmark_FOUND)
    andi_missing("Google Benchmark" libbenchmark-dev)
  endif()
endif()

# The Python module (req~python-package~1): not in the instrumented trees, whose library would
# need the sanitizer or gcov runtime inside the Python interpreter.
set(ANDI_PYTHON_MODULE OFF)
if(ANDI_PYTHON AND (ANDI_SANITIZE OR ANDI_FUZZ OR ANDI_COVERAGE))
  message(STATUS "andi: the Python module is not built in an instrumented tree (ANDI_SANITIZE, ANDI_FUZZ, ANDI_COVERAGE)")
elseif(ANDI_PYTHON)
  # Debian's interpreter, for which python3-numpy, python3-pytest and pybind11-dev are installed
  # (a python3 earlier on PATH, pyenv's say, has none of them); -DPython3_EXECUTABLE=... overrides.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 QUIET COMPONENTS Interpreter Development.Module)
  if(NOT Python3_FOUND)
    message(FATAL_ERROR
      "andi: Python 3 with its headers not found: install the Debian package python3-dev "
      "(apt-get install python3-dev, or run .ci/install-packages as root), or configure with -DANDI_PYTHON=OFF")
  endif()
  find_package(pybind11 2.10 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR
      "andi: pybind11 not found: install the Debian packages pybind11-dev python3-pybind11 "
      "(apt-get install pybind11-dev python3-pybind11, or run .ci/install-packages as root), "
      "or configure with -DANDI_PYTHON=OFF")
  endif()
  set(ANDI_PYTHON_MODULE ON)
endif()
