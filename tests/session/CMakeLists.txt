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
