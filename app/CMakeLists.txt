# app/ builds the executables and is the only place that wires objects together.
add_subdirectory(cli)
if(TURMELL_BUILD_GUI)
  add_subdirectory(gui)
  add_subdirectory(tools)
endif()
