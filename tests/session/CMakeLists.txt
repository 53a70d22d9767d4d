turmell_add_test(session_tests
  SOURCES SessionAnalysisTest.cpp DemoSessionTest.cpp SampleRecordsTest.cpp SessionWorkspaceTest.cpp
  LIBS Turmell::core
  TIMEOUT 900)
target_include_directories(session_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests")

# Progress over visits and left against right, on known visits and on the multi-visit demo.
turmell_add_test(session_progress_tests
  SOURCES PatientProgressTest.cpp KnownVisits.h
  LIBS Turmell::core
  TIMEOUT 900)
target_include_directories(session_progress_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests")

# The axis fit leaves out what the IMUs flagged (or re-solves a named wire without it): stored
# trials, export, C3D, result, and the axis error with each simulated fault against the clean
# session of the same seed; and a measurement of the IMU rotation fused into the pose (printed
# only).
turmell_add_test(session_imu_tests
  SOURCES FaultedSession.h ImuExclusionTest.cpp ImuFusionStudyTest.cpp TrialCheckCacheTest.cpp
  LIBS Turmell::report
  TIMEOUT 900)
