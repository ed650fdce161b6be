cmake_minimum_required(VERSION 3.20)
project(vdbmesh VERSION 0.1.0 LANGUAGES C CXX)   # C: ITK's config probes HDF5 with a .c file

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VDBMESH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VDBMESH_BUILD_TESTS "Build the GoogleTest suite" ON)
if(VDBMESH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(CLI11 REQUIRED)

# ---- library: everything but option parsing ------------------------------------------------
add_library(vdbmesh_core STATIC
  src/cell_table/cell_boundary.cpp
  src/cell_table/cell_table_generator.cpp
  src/cell_table/cell_tables.cpp
  src/cell_table/exact_cell_geometry.cpp
  src/cell_table/front_search.cpp
  src/cell_table/render_cell_tables.cpp
)
target_include_directories(vdbmesh_core PUBLIC include PRIVATE src)
target_compile_options(vdbmesh_core PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(vdbmesh_core PUBLIC VDBMESH_VERSION="${PROJECT_VERSION}")

# ---- the one CLI binary -----------------------------------------------------------------------
add_executable(vdbmesh
  cli/main.cpp
  cli/tables_command.cpp
)
target_link_libraries(vdbmesh PRIVATE vdbmesh_core CLI11::CLI11)
target_compile_options(vdbmesh PRIVATE -Wall -Wextra -Wpedantic)

# ---- tests ------------------------------------------------------------------------------------
if(VDBMESH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
