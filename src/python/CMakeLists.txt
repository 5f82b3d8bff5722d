# The Python module `andi` (req~python-package~1): the eval registry and conform of the oracle.
# It goes to <build>/python/, the folder to put on PYTHONPATH; the vector folder golden/vectors
# of this source tree is its default for andi.conform().
pybind11_add_module(andi_python MODULE andi_module.cpp)
set_target_properties(andi_python PROPERTIES OUTPUT_NAME andi LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_compile_definitions(andi_python PRIVATE ANDI_VECTORS_DIR="${PROJECT_SOURCE_DIR}/golden/vectors"
                                               ANDI_VERSION="${PROJECT_VERSION}")
target_link_libraries(andi_python PRIVATE andi::lib andi_warnings)
