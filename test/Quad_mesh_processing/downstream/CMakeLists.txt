# A downstream project that uses the installed package.
cmake_minimum_required(VERSION 3.16)
project(qmp_downstream LANGUAGES CXX)
find_package(Quad_mesh_processing 0.1 REQUIRED)
add_executable(downstream downstream.cpp)
target_link_libraries(downstream PRIVATE CGAL::Quad_mesh_processing)
