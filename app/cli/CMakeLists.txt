add_executable(turmell-cli
  main.cpp
  CliCommon.h
  CliCommon.cpp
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
  ExportCommand.cpp)
turmell_target_settings(turmell-cli)
target_link_libraries(turmell-cli PRIVATE Turmell::core)
