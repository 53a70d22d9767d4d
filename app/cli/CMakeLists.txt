add_executable(turmell-cli
  main.cpp
  CliCommon.h
  CliCommon.cpp
  Commands.h
  FkCommand.cpp
  WorkspaceCommand.cpp)
turmell_target_settings(turmell-cli)
target_link_libraries(turmell-cli PRIVATE Turmell::core)
