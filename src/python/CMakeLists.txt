# The Python module `andi` (req~python-package~1): the eval registry and conform of the oracle.
# It goes to <build>/python/, the folder to put on PYTHONPATH; the vector folder golden/vectors
# of this source tree is its default for andi.conform().
pybind11_add_module(andi_python MODULE andi_module.cpp)
set_target_properties(andi_python PROPERTIES OUTPUT_NAME andi LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
# Installed (dsn~python-install~1), the module goes to <prefix>/${ANDI_PYTHON_INSTALL_DIR} and the
# conformance vectors to <prefix>/share/andi/vectors, which the installed module finds from its
# own location, so that `cmake --install --prefix` may move the tree.
set(ANDI_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the Python module, relative to the prefix (put <prefix>/<dir> on PYTHONPATH)")
set(andi_vectors_install_dir ${CMAKE_INSTALL_DATADIR}/andi/vectors)
file(RELATIVE_PATH andi_vectors_from_module /${ANDI_PYTHON_INSTALL_DIR} /${andi_vectors_install_dir})
target_compile_definitions(andi_python PRIVATE ANDI_VECTORS_DIR="${PROJECT_SOURCE_DIR}/golden/vectors"
                                               ANDI_INSTALLED_VECTORS_FROM_MODULE="${andi_vectors_from_module}"
                                               ANDI_VERSION="${PROJECT_VERSION}")
target_link_libraries(andi_python PRIVATE andi::lib andi_warnings)
# OPTIONAL: the README's first command builds the library and the command line only, and an
# install after it puts those in place; the module is installed once it is built.
install(TARGETS andi_python LIBRARY DESTINATION ${ANDI_PYTHON_INSTALL_DIR} OPTIONAL)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/golden/vectors/ DESTINATION ${andi_vectors_install_dir})
