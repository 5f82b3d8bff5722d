# A project outside the tree that uses the installed package (req~cmake-package~1;
# tests/install/consumer_test.cmake builds it against a fresh install).
cmake_minimum_required(VERSION 3.25)
project(andi_consumer LANGUAGES CXX)
find_package(andi 0.1 CONFIG REQUIRED)
message(STATUS "andi ${andi_VERSION} from ${andi_DIR}")
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE andi::andi)
