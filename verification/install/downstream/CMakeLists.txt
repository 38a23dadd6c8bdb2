# A project outside fvpm that uses the installed solver library (verification/install/install_test.sh).
cmake_minimum_required(VERSION 3.25)
project(fvpm_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(fvpm 0.2 REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE fvpm::fvpm_core)
