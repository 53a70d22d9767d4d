# Support library for every test executable: the single-application main, Eigen matchers and
# the location of tests/data (TURMELL_TEST_DATA_DIR), and the path of turmell-cli.
add_library(turmell_test_support STATIC TestMain.cpp EigenMatchers.h FiniteDifference.h StudySize.h
  TestPaths.h)
add_library(Turmell::test_support ALIAS turmell_test_support)
turmell_target_settings(turmell_test_support)
target_include_directories(turmell_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(turmell_test_support PUBLIC GTest::gtest GTest::gmock Qt6::Core Eigen3::Eigen)
target_compile_definitions(turmell_test_support PUBLIC
  TURMELL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  TURMELL_CLI_PATH="$<TARGET_FILE:turmell-cli>"
  TURMELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(TURMELL_BUILD_GUI)
  add_library(turmell_test_support_gui STATIC TestMain.cpp EigenMatchers.h FiniteDifference.h
    StudySize.h TestPaths.h)
  add_library(Turmell::test_support_gui ALIAS turmell_test_support_gui)
  turmell_target_settings(turmell_test_support_gui)
  target_include_directories(turmell_test_support_gui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(turmell_test_support_gui PUBLIC GTest::gtest GTest::gmock Qt6::Widgets
                        Qt6::Test Eigen3::Eigen)
  target_compile_definitions(turmell_test_support_gui
    PUBLIC
      TURMELL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
      TURMELL_CLI_PATH="$<TARGET_FILE:turmell-cli>"
      TURMELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PRIVATE TURMELL_TEST_GUI=1)
  if(TARGET turmell)
    target_compile_definitions(turmell_test_support_gui PUBLIC TURMELL_GUI_PATH="$<TARGET_FILE:turmell>")
  endif()
endif()
