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
option(VDBMESH_BENCH "Build the Google Benchmark target (scripts/bench.sh)" OFF)
option(VDBMESH_BENCH_VTK "Build VTK's clip pipeline for comparison (scripts/bench.sh; needs libvtk9-dev)" OFF)
option(VDBMESH_FUZZ "Also build the libFuzzer targets: ASan + UBSan everywhere, coverage in the library (clang; scripts/fuzz.sh)" OFF)
option(VDBMESH_TSAN "Build with ThreadSanitizer (scripts/test.sh's tsan phase)" OFF)
option(VDBMESH_JEMALLOC "Link the CLI with jemalloc, on transparent huge pages (cli/allocator.cpp)" ON)
if(VDBMESH_FUZZ)
  set(VDBMESH_SANITIZE ON)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VDBMESH_FUZZ needs clang (CXX=clang++): libFuzzer is clang's")
  endif()
endif()
if(VDBMESH_SANITIZE)
  # One build serves the sanitized suite and the fuzz targets (scripts/test.sh); with
  # VDBMESH_FUZZ the library and the fuzz targets also carry libFuzzer's coverage counters
  # (VDBMESH_FUZZ_COVERAGE, below), and only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(
      -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/tests/fuzz/sanitizer_ignorelist.txt
      -Wno-builtin-macro-redefined "SHELL:-include ${PROJECT_SOURCE_DIR}/tests/fuzz/itk_clang_compat.h")
  endif()
endif()
if(VDBMESH_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# What the fuzzers steer by: coverage counters in the library and the fuzz targets, none in the
# CLI or the suite, which no fuzzer runs.
set(VDBMESH_FUZZ_COVERAGE)
if(VDBMESH_FUZZ)
  set(VDBMESH_FUZZ_COVERAGE -fsanitize=fuzzer-no-link
    -fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt)
endif()
if(VDBMESH_SANITIZE OR VDBMESH_TSAN)
  # The sanitizer trees compile at -O1 with line tables only (-g1, the file:line their reports
  # print), whatever the build type: the ASan cases took 8 minutes on 2 cores, 22 at -O0, and
  # a TSan translation unit compiles in 58% of its -O2 -g time (docs/testing.md).
  add_compile_options(-O1 -g1)
else()
  # RelWithDebInfo keeps line tables only as well: backtraces and perf still name file:line,
  # the code is the same bits (-g never changes it), and the OpenVDB-heavy files compile in
  # ~72% of their -O2 -g time (docs/testing.md). Configure Debug to see locals in a debugger.
  add_compile_options($<$<CONFIG:RelWithDebInfo>:-g1>)
endif()

# Debian's FindOpenVDB.cmake lives outside CMake's default module path.
foreach(dir "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB" "/usr/local/lib/cmake/OpenVDB")
  if(EXISTS "${dir}/FindOpenVDB.cmake")
    list(APPEND CMAKE_MODULE_PATH "${dir}")
  endif()
endforeach()
set(CMAKE_FIND_PACKAGE_PREFER_CONFIG ON)
find_package(OpenVDB 10 REQUIRED COMPONENTS openvdb)   # note: sets BUILD_SHARED_LIBS ON
find_package(TBB REQUIRED COMPONENTS tbb)
# The ITK modules the library uses; the installed package asks for the same (cmake/vdbmeshConfig.cmake.in).
set(VDBMESH_ITK_COMPONENTS ITKIOImageBase ITKIONIFTI ITKIONRRD ITKIOMeta ITKIOGDCM ITKDistanceMap
  ITKSmoothing ITKBinaryMathematicalMorphology)
find_package(ITK REQUIRED COMPONENTS ${VDBMESH_ITK_COMPONENTS})
include(${ITK_USE_FILE})
find_package(OpenSSL REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

# ---- library: everything but option parsing ------------------------------------------------
add_library(vdbmesh_core STATIC
  # First: the longest files (vdb_trees.h), so that they do not end the build alone.
  src/util/vdb_trees/float_tree.cpp
  src/util/vdb_trees/mask_tree.cpp
  src/util/vdb_trees/uint32_tree.cpp
  src/util/atomic_file.cpp
  src/util/errors.cpp
  src/util/exact_sum.cpp
  src/util/file_hash.cpp
  src/util/interruption.cpp
  src/util/memory_guard.cpp
  src/util/release_memory.cpp
  src/util/spill_file.cpp
  src/util/whole_file.cpp
  src/read/byte_source.cpp
  src/read/data_file_list.cpp
  src/read/dicom_pixel_check.cpp
  src/read/dicom_series.cpp
  src/read/image_io.cpp
  src/read/hounsfield.cpp
  src/read/image_stats.cpp
  src/read/metaimage_header.cpp
  src/read/metaimage_slices.cpp
  src/read/nifti_raw_check.cpp
  src/read/nifti_slices.cpp
  src/read/nifti_sform.cpp
  src/read/nrrd_header.cpp
  src/read/nrrd_slices.cpp
  src/read/phantom.cpp
  src/read/trabecular_phantom.cpp
  src/read/read_scan.cpp
  src/read/scan.cpp
  src/read/stream_scan.cpp
  src/prepare/image_filters.cpp
  src/prepare/label_map.cpp
  src/prepare/label_names.cpp
  src/prepare/prepare_field.cpp
  src/prepare/voxel_components.cpp
  src/mesher/cell_tables.cpp
  src/mesher/classification_grids.cpp
  src/mesher/inside_mask.cpp
  src/mesher/mesh_memory_guard.cpp
  src/mesher/mesh_scan.cpp
  src/mesher/mesher_kernels.cpp
  src/mesher/mesh_voxels.cpp
  src/mesher/slab_order.cpp
  src/mesh/boundary_faces.cpp
  src/mesh/mesh_blocks.cpp
  src/mesh/mesh_components.cpp
  src/mesh/mesh_elements.cpp
  src/mesh/id_limit.cpp
  src/improve/corner_warp.cpp
  src/improve/improve_mesh.cpp
  src/improve/hex_split.cpp
  src/improve/node_colours.cpp
  src/improve/node_relax.cpp
  src/improve/surface_index.cpp
  src/improve/tet_stars.cpp
  src/improve/warp_merge.cpp
  src/slabs/mesh_in_slabs.cpp
  src/slabs/slab_mesh.cpp
  src/slabs/slab_parts.cpp
  src/slabs/slab_plan.cpp
  src/fe/bone_materials.cpp
  src/fe/fe_sets.cpp
  src/fe/load_case.cpp
  src/fe/quadratic_mesh.cpp
  src/quality/element_quality.cpp
  src/quality/mesh_quality.cpp
  src/quality/sdf_sweep.cpp
  src/write/inp_mesh_lines.cpp
  src/write/surface_elements.cpp
  src/write/vdb_file.cpp
  src/write/vtu_compression.cpp
  src/write/write_fe_model.cpp
  src/write/write_gmsh.cpp
  src/write/write_inp_parts.cpp
  src/write/write_mesh.cpp
  src/write/write_mesh_parts.cpp
  src/write/write_vtu_parts.cpp
  src/write/write_results.cpp
  src/write/write_surface.cpp
  src/readback/ccx_results.cpp
  src/readback/inp_deck.cpp
  src/readback/load_case_result.cpp
  src/readback/vtu_mesh.cpp
  src/pipeline/check_params.cpp
  src/pipeline/fe_stage.cpp
  src/pipeline/mesh_field.cpp
  src/pipeline/mesh_sizes.cpp
  src/pipeline/parameter_record.cpp
  src/pipeline/parameter_rules.cpp
  src/pipeline/pipeline_report.cpp
  src/pipeline/progress.cpp
  src/pipeline/read_field.cpp
  src/pipeline/run_pipeline.cpp
  src/pipeline/write_result.cpp
)
target_include_directories(vdbmesh_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include> PRIVATE src)
if(VDBMESH_SANITIZE)
  # ITK 5.2's neighborhood iterators (itkConstNeighborhoodIterator.hxx, instantiated here by the
  # distance map and morphology filters) offset a null pointer, which UBSan's pointer-overflow
  # check aborts on. That is ITK's header code, not ours: only this check, only these files.
  set_source_files_properties(src/prepare/label_map.cpp src/prepare/image_filters.cpp
    PROPERTIES COMPILE_OPTIONS "-fno-sanitize=pointer-overflow")
endif()
# With UBSan's object-size check, clang 14 finds even std::array's subscript and vec3.h's sub()
# too large to inline, at any -O level: the element-quality and relaxation loops then spend
# more time in calls than in sums (the DICOM case's relaxation 36 -> 26 s once inlined). The
# mesh-level kernels (files without OpenVDB, each compiled in a few seconds) get a higher
# inline threshold instead; every check stays.
if(VDBMESH_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(VDBMESH_KERNEL_INLINING -mllvm -inline-threshold=2000)
  set_source_files_properties(
    src/mesh/boundary_faces.cpp src/prepare/voxel_components.cpp src/improve/corner_warp.cpp src/quality/element_quality.cpp
    src/fe/fe_sets.cpp src/improve/hex_split.cpp src/improve/node_relax.cpp src/improve/node_colours.cpp src/mesh/mesh_components.cpp
    src/mesh/mesh_elements.cpp src/fe/quadratic_mesh.cpp src/improve/surface_index.cpp src/improve/warp_merge.cpp
    src/tables/cell_boundary.cpp src/tables/cell_table_generator.cpp
    src/tables/exact_cell_geometry.cpp src/tables/front_search.cpp
    PROPERTIES COMPILE_OPTIONS "${VDBMESH_KERNEL_INLINING}")
endif()
# No fused multiply-adds, whatever a toolchain's default: the node positions and every decision
# made from a measure must be the same bits on every machine of a cluster (docs/design.md §9).
target_compile_options(vdbmesh_core PRIVATE -Wall -Wextra -Wpedantic -ffp-contract=off ${VDBMESH_FUZZ_COVERAGE})
target_compile_definitions(vdbmesh_core PUBLIC VDBMESH_VERSION="${PROJECT_VERSION}")
target_link_libraries(vdbmesh_core PUBLIC OpenVDB::openvdb TBB::tbb nlohmann_json::nlohmann_json PRIVATE ${ITK_LIBRARIES} OpenSSL::Crypto ZLIB::ZLIB)

# ---- the cell-table generator: derives the tables of src/mesher/cell_tables.inc from their rules
# (docs/design.md §3). `vdbmesh tables` and the tests link it; the library does not: it reads the
# checked-in tables, which a test compares with the generator's output.
add_library(vdbmesh_tables STATIC
  src/tables/cell_boundary.cpp
  src/tables/cell_table_generator.cpp
  src/tables/exact_cell_geometry.cpp
  src/tables/front_search.cpp
  src/tables/render_cell_tables.cpp
)
target_include_directories(vdbmesh_tables
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> PRIVATE src)
target_compile_options(vdbmesh_tables PRIVATE -Wall -Wextra -Wpedantic ${VDBMESH_FUZZ_COVERAGE})

# ---- the one CLI binary -----------------------------------------------------------------------
add_executable(vdbmesh
  cli/allocator.cpp
  cli/batch_command.cpp
  cli/batch_manifest.cpp
  cli/child_process.cpp
  cli/fe_run_command.cpp
  cli/info_command.cpp
  cli/main.cpp
  cli/mesh_command.cpp
  cli/option_names.cpp
  cli/output_files.cpp
  cli/phantom_command.cpp
  cli/quality_command.cpp
  cli/stage_timer.cpp
  cli/sweep_command.cpp
  cli/tables_command.cpp
)
target_link_libraries(vdbmesh PRIVATE vdbmesh_core vdbmesh_tables CLI11::CLI11 nlohmann_json::nlohmann_json)
# The sanitizers bring their own malloc, so those builds keep glibc's.
if(VDBMESH_JEMALLOC AND NOT (VDBMESH_SANITIZE OR VDBMESH_TSAN))
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(JEMALLOC REQUIRED IMPORTED_TARGET jemalloc)
  target_link_libraries(vdbmesh PRIVATE PkgConfig::JEMALLOC)
  target_compile_definitions(vdbmesh PRIVATE VDBMESH_WITH_JEMALLOC=1)
  set(VDBMESH_CLI_USES_JEMALLOC ON)   # tests/cli/test_profile.cpp checks the report says so
endif()
target_compile_options(vdbmesh PRIVATE -Wall -Wextra -Wpedantic)
# The CLI's files are compiled in batches (CMake's unity build): each batch parses CLI11, the
# JSON library and the stage headers once and, above all, emits CLI11's inline functions once
# (every function of CLI11 2.1 is inline): 133 s -> 51 s of compile with GCC, 145 s -> 66 s
# with clang and ASan (docs/testing.md). Not the library, whose files are heavy in code
# generation, not parsing (it gained nothing); the suite only with GCC (clang: slower in batches).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(VDBMESH_UNITY_BUILD ON)
else()
  set(VDBMESH_UNITY_BUILD OFF)
endif()
set_target_properties(vdbmesh PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)

# ---- the library's example: one call meshes a file (README) ---------------------------------
add_executable(mesh_file examples/mesh_file.cpp)
target_link_libraries(mesh_file PRIVATE vdbmesh_core)
target_compile_options(mesh_file PRIVATE -Wall -Wextra -Wpedantic)

# ---- install: the library as a CMake package (find_package(vdbmesh)), its headers, the CLI -----
# A C++ program links vdbmesh::vdbmesh and includes "vdbmesh/vdbmesh.h"; examples/CMakeLists.txt
# is such a program, and tests/installed_package.sh builds it against an installed copy.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set_target_properties(vdbmesh_core PROPERTIES EXPORT_NAME vdbmesh)
install(TARGETS vdbmesh_core EXPORT vdbmeshTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS vdbmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/vdbmesh DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  PATTERN tables EXCLUDE)   # the generator's headers: its library is not installed
set(VDBMESH_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vdbmesh)
install(EXPORT vdbmeshTargets NAMESPACE vdbmesh:: DESTINATION ${VDBMESH_PACKAGE_DIR})
configure_package_config_file(cmake/vdbmeshConfig.cmake.in
  ${PROJECT_BINARY_DIR}/vdbmeshConfig.cmake INSTALL_DESTINATION ${VDBMESH_PACKAGE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vdbmeshConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vdbmeshConfig.cmake ${PROJECT_BINARY_DIR}/vdbmeshConfigVersion.cmake
  DESTINATION ${VDBMESH_PACKAGE_DIR})

# ---- tests ------------------------------------------------------------------------------------
if(VDBMESH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# ---- fuzz targets (scripts/fuzz.sh) ---------------------------------------------------------
if(VDBMESH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# ---- benchmarks (scripts/bench.sh) ------------------------------------------------------------
if(VDBMESH_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(vdbmesh_bench bench/bench_mesh.cpp)
  target_link_libraries(vdbmesh_bench PRIVATE vdbmesh_core benchmark::benchmark)
  target_include_directories(vdbmesh_bench PRIVATE src)   # the mesher's kernels, timed alone
endif()
# VTK's clip pipeline, the comparison of docs/benchmarks.md; links nothing of vdbmesh.
if(VDBMESH_BENCH_VTK)
  find_package(VTK REQUIRED COMPONENTS IOImage IOXML FiltersGeneral)
  add_executable(vtk_clip_pipeline bench/vtk_clip_pipeline.cpp)
  target_link_libraries(vtk_clip_pipeline PRIVATE ${VTK_LIBRARIES})
endif()
