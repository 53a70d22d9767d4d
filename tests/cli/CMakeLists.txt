# Runs the real turmell-cli executable as a user would, through QProcess.
turmell_add_test(cli_tests SOURCES CliRunner.h FkCliTest.cpp WorkspaceCliTest.cpp
  FitCliTest.cpp
  DeviceCliTest.cpp
  TrilaterateCliTest.cpp
  OptionsCliTest.cpp
  LIBS Turmell::core)
add_dependencies(cli_tests turmell-cli)

# db check/backup/restore and export, against databases the storage library writes; progress on
# a database with known visits.
turmell_add_test(storage_cli_tests SOURCES CliRunner.h DbCliTest.cpp ProgressCliTest.cpp
  LIBS Turmell::core)
add_dependencies(storage_cli_tests turmell-cli)

# account, and the sign-in of every command that reads or changes clinical data (issue 18).
turmell_add_test(account_cli_tests SOURCES CliRunner.h AccountCliTest.cpp LIBS Turmell::core
  TIMEOUT 600)
add_dependencies(account_cli_tests turmell-cli)
target_include_directories(storage_cli_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests")

# demo, and export --poses -> fit reproducing the stored result.
turmell_add_test(session_cli_tests SOURCES CliRunner.h DemoCommandTest.cpp LIBS Turmell::report
  TIMEOUT 600)
add_dependencies(session_cli_tests turmell-cli)

# simulate, decode and record (record against the simulated device on a socat pty pair).
turmell_add_test(link_cli_tests
  SOURCES CliRunner.h SimulateCliTest.cpp DecodeCliTest.cpp RecordCliTest.cpp
  LIBS Turmell::core Qt6::SerialPort)
add_dependencies(link_cli_tests turmell-cli)

# calibrate (issue 8): known offsets and scales, refusals, --device/--save.
turmell_add_test(calibrate_cli_tests SOURCES CliRunner.h CalibrateCommandTest.cpp
  LIBS Turmell::core)
add_dependencies(calibrate_cli_tests turmell-cli)

# report: PDF (read back with pdftotext), CSV, audit entry and errors, on demo-session
# databases.
turmell_add_test(report_cli_tests SOURCES CliRunner.h ReportCommandTest.cpp LIBS Turmell::core
  TIMEOUT 600)
add_dependencies(report_cli_tests turmell-cli)

# Input gates, safe files, exit codes, bounded work, concurrency (docs/reliability.md): each case
# of the reliability review as a test of the real turmell-cli.
turmell_add_test(reliability_cli_tests
  SOURCES CliRunner.h ReliabilityFixture.h SafeFilesCliTest.cpp ExitCodesCliTest.cpp
  FitGatesCliTest.cpp CalibrationGatesCliTest.cpp DbSafetyCliTest.cpp
  ConcurrencyCliTest.cpp BoundedWorkCliTest.cpp CsvCliTest.cpp
  LIBS Turmell::core
  TIMEOUT 900)
add_dependencies(reliability_cli_tests turmell-cli)
