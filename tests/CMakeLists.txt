find_package(GTest 1.12 REQUIRED)
include(TurmellTesting)

add_subdirectory(support)

# The longest tests start first. A clean clone has no CTestCostData.txt, so ctest would otherwise
# run them in declaration order, and a three-minute test starting last leaves one of CI's two
# cores idle at the end. turmell_add_test() and turmell_add_benchmark() give a test the COST
# named here: the seconds it took in a full run on the 2-core machine under the sanitizers (only
# the order matters).
foreach(pair
    session_imu_tests:220 session_tests:176 session_cli_tests:126 acquisition_imu_tests:116
    app_walk_tests:96 analysis_identifiability_tests:80 report_tests:79 storage_tests:78
    report_progress_tests:74 app_progress_tests:73 app_session_tests:72 app_imu_check_tests:70
    app_report_export_tests:60 app_analysis_tests:60 reliability_cli_tests:54
    app_calibration_tests:51 session_progress_tests:49 app_tests:46 report_cli_tests:46
    analysis_tests:43)
  string(REPLACE ":" ";" parts "${pair}")
  list(GET parts 0 test)
  list(GET parts 1 cost)
  set(TURMELL_TEST_COST_${test} ${cost})
endforeach()

# One folder per area; each adds its executables with turmell_add_test().
set(TURMELL_TEST_AREAS
  geometry kinematics protocol device acquisition analysis model storage session report firmware
  cli packaging architecture)
if(TURMELL_BUILD_GUI)
  list(APPEND TURMELL_TEST_AREAS ui app)
endif()
foreach(area IN LISTS TURMELL_TEST_AREAS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()

if(TURMELL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

