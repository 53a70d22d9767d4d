add_executable(turmell-cli
  main.cpp
  CliCommon.h
  CliCommon.cpp
  FaultOptions.h
  FaultOptions.cpp
  Commands.h
  FkCommand.cpp
  WorkspaceCommand.cpp
  DeviceCommand.cpp
  TrilaterateCommand.cpp
  FitCommand.cpp
  SimulateCommand.cpp
  DecodeCommand.cpp
  RecordCommand.cpp
  CaptureCommand.cpp
  DbCommand.cpp
  ExportCommand.cpp
  CalibrateCommand.cpp
  DemoCommand.cpp
  ReportCommand.cpp
  ProgressCommand.cpp
  SignIn.h
  SignIn.cpp
  AccountCommand.cpp)
turmell_target_settings(turmell-cli)
set(TURMELL_CLI_USES io kinematics protocol device acquisition analysis storage session report)
turmell_check_uses(cli ${TURMELL_CLI_USES})
list(TRANSFORM TURMELL_CLI_USES PREPEND Turmell::)
target_link_libraries(turmell-cli PRIVATE ${TURMELL_CLI_USES})
