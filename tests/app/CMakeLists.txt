# The turmell executable end to end, under Xvfb with Qt3D's OpenGL renderer.
if(TARGET turmell)
  turmell_add_test(app_tests XVFB TIMEOUT 600
    SOURCES DemoScreenshotTest.cpp
    LIBS Qt6::Gui)
  add_dependencies(app_tests turmell)

  # The calibration in use as the application reads it from the records (age, device, --demo).
  turmell_add_test(app_calibration_tests XVFB TIMEOUT 600
    SOURCES CalibrationInUseTest.cpp
    LIBS Turmell::core)
  add_dependencies(app_calibration_tests turmell)

  # The application's analysis stores the fit of the session's stored poses (session area).
  turmell_add_test(app_analysis_tests XVFB TIMEOUT 600
    SOURCES StoredAnalysisTest.cpp
    LIBS Turmell::core)
  add_dependencies(app_analysis_tests turmell)
endif()

# A device that disappears and comes back: the notice, the banner and the capture, in the window
# and controller linked from Turmell::gui_app (socat pseudo-terminals; skipped without socat).
if(TARGET turmell_gui_app)
  # With turmell --port DEV [--baud N]: the executable connects at start, refuses bad options.
  turmell_add_test(app_reconnect_tests XVFB TIMEOUT 600
    SOURCES ReconnectNoticeTest.cpp PortOptionTest.cpp
    LIBS Turmell::gui_app Qt6::SerialPort Qt6::Test)
  target_include_directories(app_reconnect_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/acquisition)
  add_dependencies(app_reconnect_tests turmell)

  # The Report view's export through the save dialog, after the in-process demo session.
  turmell_add_test(app_report_export_tests XVFB TIMEOUT 600
    SOURCES ReportExportTest.cpp
    LIBS Turmell::gui_app Qt6::Test)

  # The sign-in, the idle lock and the first administrator (issue 18).
  turmell_add_test(app_sign_in_tests XVFB TIMEOUT 300
    SOURCES SignInTest.cpp
    LIBS Turmell::gui_app Qt6::Test)

  # The records checked against their audit log when the window opens them.
  turmell_add_test(app_records_check_tests XVFB TIMEOUT 300
    SOURCES RecordsCheckTest.cpp
    LIBS Turmell::gui_app Qt6::Test)

  # The IMU cross-check on the capture screen, with a slack wire injected into the demo.
  turmell_add_test(app_imu_check_tests XVFB TIMEOUT 600
    SOURCES ImuCheckTest.cpp
    LIBS Turmell::gui_app Qt6::Test)

  # One session on screen: switching sessions and patients leaves no view with another's data.
  turmell_add_test(app_session_tests XVFB TIMEOUT 900
    SOURCES SessionSwitchTest.cpp
    LIBS Turmell::gui_app Qt6::Test)

  # A whole session as a physiotherapist meets it, driven through the real window: new patient,
  # calibrate, register, capture, analyse, report, restart, the other side.
  turmell_add_test(app_walk_tests XVFB TIMEOUT 900
    SOURCES SessionWalkTest.cpp
    LIBS Turmell::gui_app Qt6::Test)

  # The Progress view over known visits, and turmell --demo --visits ending on it.
  turmell_add_test(app_progress_tests XVFB TIMEOUT 600
    SOURCES ProgressViewTest.cpp
    LIBS Turmell::gui_app Qt6::Test)
  target_include_directories(app_progress_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/session)

  # Crash resume: a turmell-cli capture killed mid-trial, then the next start offers to resume.
  turmell_add_test(app_crash_resume_tests XVFB TIMEOUT 600
    SOURCES CrashResumeTest.cpp
    LIBS Turmell::gui_app Qt6::Test)
  add_dependencies(app_crash_resume_tests turmell-cli)
endif()

# turmell --help, --version and a start with no display at all (no Xvfb: that is the point).
if(TARGET turmell)
  turmell_add_test(app_no_display_tests
    SOURCES NoDisplayTest.cpp
    LIBS Qt6::Core Turmell::core)
  target_compile_definitions(app_no_display_tests PRIVATE
    TURMELL_GUI_PATH="$<TARGET_FILE:turmell>")
  add_dependencies(app_no_display_tests turmell)
endif()
