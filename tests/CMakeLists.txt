find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)
include(GoogleTest)

# The test files of the parallel stages: the TBB passes (classify, number, emit, each kernel
# alone, quality, quadratic elevation, the sweep, the split and the relaxation colour by colour),
# the streamed read (a reading thread beside TBB), the CLI with --threads and two pipeline calls
# side by side with a cancel. The TSan tree builds these alone and runs every case they hold.
set(vdbmesh_parallel_stage_tests
  mesher/test_mesh_scan.cpp
  mesher/test_mesher_kernels.cpp
  quality/test_mesh_quality.cpp
  fe/test_quadratic_mesh.cpp
  quality/test_sdf_sweep.cpp
  cli/test_cli.cpp
  cli/test_faults.cpp
  read/test_stream_scan.cpp
  pipeline/test_vdbmesh.cpp
  improve/test_node_colours.cpp
  improve/test_node_relax_threads.cpp
)
set(vdbmesh_other_tests
  mesher/test_cube.cpp
  mesher/test_cell_tables.cpp
  mesher/test_cell_assembly.cpp
  cli/test_batch.cpp
  fe/test_calculix.cpp
  improve/test_corner_warp.cpp
  improve/test_node_relax.cpp
  improve/test_surface_index.cpp
  improve/test_tet_stars.cpp
  mesher/test_edge_parameter.cpp
  write/test_write_mesh.cpp
  write/test_zlib_blocks.cpp
  quality/test_element_quality.cpp
  fe/test_fe_model.cpp
  readback/test_inp_deck.cpp
  fe/test_fe_study.cpp
  fe/test_fe_torsion.cpp
  prepare/test_label_map.cpp
  mesher/test_mesh_invariants.cpp
  quality/test_hex_quality_cache.cpp
  prepare/test_prepare_field.cpp
  cli/test_profile.cpp
  cli/test_slabs_cli.cpp
  read/test_read_scan.cpp
  util/test_errors.cpp
  util/test_exact_sum.cpp
  mesher/test_slab_order.cpp
  slabs/test_mesh_in_slabs.cpp
  util/test_vec3.cpp
  util/test_whole_file.cpp
  util/test_atomic_file.cpp
  util/test_spill_file.cpp
  mesher/test_inside_rule.cpp
  mesher/test_lattice_edge.cpp
  write/test_inp_dialect.cpp
  util/test_file_hash.cpp
  mesher/test_mesh_memory_guard.cpp
  util/test_memory_guard.cpp
  mesher/test_inside_mask.cpp
  improve/test_improve_mesh.cpp
  prepare/test_label_names.cpp
  readback/test_vtu_mesh.cpp
  read/test_scan_geometry.cpp
  read/test_dense_image.cpp
  mesh/test_mesh_components.cpp
  mesh/test_element_faces.cpp
  pipeline/test_pipeline_stage.cpp
  mesher/test_classification_grids.cpp
  prepare/test_voxel_components.cpp
  read/test_scan.cpp
  mesh/test_volume_mesh.cpp
  tables/test_exact_cell_geometry.cpp
  mesh/test_boundary_faces.cpp
  mesh/test_id_limit.cpp
  fe/test_bone_materials.cpp
  tables/test_cell_table_generator.cpp
  prepare/test_image_filters.cpp
  readback/test_ccx_results.cpp
  readback/test_load_case_result.cpp
  write/test_write_results.cpp
  read/test_image_stats.cpp
  util/test_interruption.cpp
  fe/test_fe_sets.cpp
  read/test_phantom.cpp
  read/test_trabecular_phantom.cpp
  read/test_image_io.cpp
  pipeline/test_pipeline_report.cpp
  prepare/test_prepare_report.cpp
  read/test_dicom_series.cpp
  util/test_vdb_trees.cpp
  fe/test_load_case.cpp
  cli/test_option_contract.cpp
  pipeline/test_parameter_record.cpp
  pipeline/test_parameter_rules.cpp
  cli/test_mesh_records.cpp
  read/test_hounsfield.cpp
  read/test_nifti_sform.cpp
  read/test_nrrd_header.cpp
  read/test_dicom_pixel_check.cpp
  read/test_stream_formats.cpp
)
if(VDBMESH_TSAN)
  set(vdbmesh_other_tests)
endif()
add_executable(vdbmesh_tests
  support/block_mesher.cpp
  support/fe_cylinder.cpp
  support/mesh_files.cpp
  support/mesh_invariants.cpp
  support/mesh_pipeline.cpp
  support/mesh_validity.cpp
  support/random_bumps.cpp
  support/run_command.cpp
  support/stream_match.cpp
  support/temp_dir.cpp
  ${vdbmesh_parallel_stage_tests}
  ${vdbmesh_other_tests}
  ${PROJECT_SOURCE_DIR}/cli/option_names.cpp
)
target_include_directories(vdbmesh_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(vdbmesh_tests PRIVATE vdbmesh_core vdbmesh_tables ${ITK_LIBRARIES} nlohmann_json::nlohmann_json ZLIB::ZLIB GTest::gtest GTest::gtest_main)
target_compile_options(vdbmesh_tests PRIVATE -Wall -Wextra)
target_compile_definitions(vdbmesh_tests PRIVATE
  VDBMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VDBMESH_CLI="$<TARGET_FILE:vdbmesh>"
  VDBMESH_RSS_PROBE="$<TARGET_FILE:peak_rss_probe>"
  VDBMESH_MESH_FILE="$<TARGET_FILE:mesh_file>")
# The installed package, built against by examples/ out of tree: in the normal tree only, whose
# archive is what users install (a sanitizer tree's would need its runtime at the example's link).
if(NOT (VDBMESH_SANITIZE OR VDBMESH_TSAN))
  add_test(NAME InstalledPackage.ExampleBuildsAgainstIt
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_package.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(InstalledPackage.ExampleBuildsAgainstIt PROPERTIES LABELS cli COST 30)
endif()
if(VDBMESH_CLI_USES_JEMALLOC)
  target_compile_definitions(vdbmesh_tests PRIVATE VDBMESH_CLI_JEMALLOC=1)
endif()
# In batches of 8 files with GCC, like the CLI (top CMakeLists.txt): 245 s -> 124 s of compile.
set_target_properties(vdbmesh_tests PROPERTIES UNITY_BUILD ${VDBMESH_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 8)
if(VDBMESH_KERNEL_INLINING)
  # The suite's own mesh checkers and readers, like the library's kernels (top CMakeLists.txt).
  set_source_files_properties(support/block_mesher.cpp support/mesh_files.cpp support/mesh_invariants.cpp
    support/mesh_validity.cpp PROPERTIES COMPILE_OPTIONS "${VDBMESH_KERNEL_INLINING}")
endif()
if(VDBMESH_SANITIZE)
  # The test files of reading, writing, the CLI and the pipeline at -O0 in the asan tree: their
  # cases' time is the library and the CLI they call (-O1), while their own ITK, OpenVDB and
  # JSON templates took nearly half of the suite's compile at -O1 (229 of 495 s; test_read_scan.cpp
  # 44 s, 14 at -O0).
  foreach(file IN LISTS vdbmesh_other_tests vdbmesh_parallel_stage_tests)
    if(file MATCHES "^(read|write|readback|cli|pipeline)/")
      set_property(SOURCE ${file} APPEND PROPERTY COMPILE_OPTIONS -O0)
    endif()
  endforeach()
endif()
add_executable(peak_rss_probe support/peak_rss_probe.cpp)
add_dependencies(vdbmesh_tests vdbmesh peak_rss_probe mesh_file)
gtest_discover_tests(vdbmesh_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# Labels and costs per case (test_labels.cmake), read by ctest after the discovered cases; the
# costs are this kind of tree's own.
if(VDBMESH_TSAN)
  set(tree tsan)
elseif(VDBMESH_SANITIZE)
  set(tree asan)
else()
  set(tree normal)
endif()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/test_tree.cmake" "set(VDBMESH_TEST_TREE ${tree})\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
  "${CMAKE_CURRENT_BINARY_DIR}/test_tree.cmake" "${CMAKE_CURRENT_SOURCE_DIR}/test_labels.cmake")
