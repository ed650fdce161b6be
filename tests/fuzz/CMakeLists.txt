# libFuzzer targets (scripts/fuzz.sh). Configured only with VDBMESH_FUZZ=ON and clang, which
# instruments the whole build (add_compile_options in the top CMakeLists.txt).
set(VDBMESH_FUZZ_TARGETS fuzz_mesher fuzz_mesh_readers fuzz_ccx_results fuzz_scan_inputs)
foreach(target ${VDBMESH_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE vdbmesh_core ZLIB::ZLIB)
  target_compile_options(${target} PRIVATE ${VDBMESH_FUZZ_COVERAGE})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The mesher target checks with the tests' independent invariant checker.
target_sources(fuzz_mesher PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/support/mesh_invariants.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/mesh_pipeline.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/mesh_files.cpp)
