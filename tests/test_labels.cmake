# Read by ctest after the discovered GoogleTest cases (TEST_INCLUDE_FILES): gives each case its
# labels, its cost and the VDBMESH_TEST_LABELS that tests/support/run_command.cpp checks.
#   unit        launches neither the CLI nor CalculiX (scripts/test.sh --quick runs these
#               minus exhaustive and slow)
#   cli         launches the vdbmesh CLI
#   fe          launches CalculiX (directly or through `vdbmesh fe-run`)
#   exhaustive  a proof over every case of the cell tables
#   slow        a unit case of more than ~5 s in the normal build
# A case that launches the CLI or ccx without the label fails (run_command.cpp), so these lists
# cannot drift from what the cases do.
#
# COST: seconds measured in the tree's own build (docs/testing.md; scripts/test_timings.py
# prints these lists from a run), so that ctest starts the longest cases first and both cores
# stay busy to the end. Cases not listed cost 0 and run last.

set(vdbmesh_fe_cases
  "^CalculiX\\."
  "^FeModel\\.(CompressedCylinderMatchesEAStrain|ObliqueAxisGivesTheAxisAlignedAnswers|RigidPlatesCarryTheSameLoad|L3DeckWithBoneMaterialsRunsInCalculix)$"
  "^FeRun\\."
  "^Modes/CylinderTorsion\\.")
set(vdbmesh_cli_cases
  "^Batch\\." "^BatchManifest\\." "^Cli\\." "^Faults\\." "^Profile\\." "^QualityCommand\\."
  "^ClassificationGrids\\." "^CompressedVtu\\." "^ExchangeFormatsOrder\\." "^Modes/ExchangeFormats\\."
  "^LabelMaps\\." "^CornerWarp\\.CommandLineOption$" "^NodeRelax\\.CommandLineOption$"
  "^FeModel\\.IslandsAreRefusedForADeck$" "^PrepareField\\.SharedL3ScanBecomesOneSolid$"
  "^ScanInput\\.(BrokenInputFailsClearlyWithBoundedMemory|DicomSeriesLandsWhereItsHeadersSay|PermutedNiftiLandsWhereItsAffineSays|SformItkRefusesLandsWhereNibabelPutsIt|NrrdThatVtkReadsIsRead)$"
  "^SdfSweep\\.CommandWritesCsvAndPlot$" "^Pipeline\\.ExampleEqualsTheCliByteForByte$" "^StreamScan\\.MeshCommandWritesTheSameFileStreamedOrNot$"
  "^OptionContract\\." "^SlabsCli\\." "^MeshRecords\\." "^Hounsfield\\.BoneMaterialsNeedHuOrTheirCalibration$")
set(vdbmesh_exhaustive_cases "^CellTables\\." "^CellAssembly\\.EveryPairOfFaceAdjacentCells$")
set(vdbmesh_slow_cases
  "^MeshScan\\.(RandomIntegerVolumesWithTies|OutputIsByteIdenticalForAnyThreadCount|AnalyticShapesInEveryModeAndSdf)$"
  "^CellAssembly\\.RandomBlocksOfEightCells$" "^NodeRelax\\.RandomVolumesStayValidWithTheirBoundary$"
  "^CornerWarp\\.RandomVolumesStayValid$"
  "^NodeColours\\.(WarpedMeshesKeepOneColourOutOfEveryTet|BoundaryNodesStayWithinAQuarterVoxelOnEveryAxis)$"
  "^MeshInSlabs\\.(SameMeshAndCountsAsWholeForAnySlabCount|ADifferenceTravelsNoFurtherThanTheGhostDepth)$")

include("${CMAKE_CURRENT_LIST_DIR}/test_costs.cmake")

function(vdbmesh_matches_any name out)
  set(${out} FALSE PARENT_SCOPE)
  foreach(pattern IN LISTS ARGN)
    if(name MATCHES "${pattern}")
      set(${out} TRUE PARENT_SCOPE)
      return()
    endif()
  endforeach()
endfunction()

foreach(test IN LISTS vdbmesh_tests_TESTS)
  # A parameterized case's ctest name ends in "  # GetParam() = ...", with pointers in it.
  string(REGEX REPLACE "  # GetParam.*" "" case "${test}")
  vdbmesh_matches_any("${case}" is_fe ${vdbmesh_fe_cases})
  vdbmesh_matches_any("${case}" is_cli ${vdbmesh_cli_cases})
  if(is_fe)
    set(labels fe)
  elseif(is_cli)
    set(labels cli)
  else()
    set(labels unit)
  endif()
  vdbmesh_matches_any("${case}" is_exhaustive ${vdbmesh_exhaustive_cases})
  vdbmesh_matches_any("${case}" is_slow ${vdbmesh_slow_cases})
  if(is_exhaustive)
    list(APPEND labels exhaustive)
  endif()
  if(is_slow)
    list(APPEND labels slow)
  endif()
  string(REPLACE ";" "," labels_env "${labels}")
  set(cost 0)
  if(DEFINED "vdbmesh_cost_${VDBMESH_TEST_TREE}_${case}")
    set(cost "${vdbmesh_cost_${VDBMESH_TEST_TREE}_${case}}")
  endif()
  set_tests_properties("${test}" PROPERTIES LABELS "${labels}" COST "${cost}"
    ENVIRONMENT "VDBMESH_TEST_LABELS=${labels_env}")
endforeach()
