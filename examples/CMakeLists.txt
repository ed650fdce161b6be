# The library's example as a project of its own, against an installed vdbmesh:
#   cmake --install build --prefix PREFIX
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-example
# (the project's own build makes the same program, build/mesh_file, from the source tree).
cmake_minimum_required(VERSION 3.20)
project(vdbmesh_example LANGUAGES C CXX)   # C: ITK's config probes HDF5 with a .c file

find_package(vdbmesh REQUIRED)
add_executable(mesh_file mesh_file.cpp)
target_link_libraries(mesh_file PRIVATE vdbmesh::vdbmesh)
