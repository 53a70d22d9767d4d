# Everything of the application but main(): a library, so that tests can build the window and
# its controller as main.cpp does (tests/app/ReconnectNoticeTest.cpp).
add_library(turmell_gui_app STATIC
  LinkWorker.cpp
  LinkWorker.h
  ProgressPreparation.cpp
  ProgressPreparation.h
  ResultPreparation.cpp
  ResultPreparation.h
  SaveDialog.cpp
  SaveDialog.h
  EnumMapping.h
  SessionController.cpp
  SessionCapture.cpp
  SessionLink.cpp
  SessionRecords.cpp
  SessionResults.cpp
  SessionDemo.cpp
  SessionAccounts.cpp
  IdleWatcher.h
  SessionExports.cpp
  SessionReports.cpp
  WorkerPriority.h
  SessionController.h
  StallMonitor.h
  WizardSource.cpp
  WizardSource.h)
add_library(Turmell::gui_app ALIAS turmell_gui_app)
turmell_target_settings(turmell_gui_app)
target_include_directories(turmell_gui_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set(TURMELL_GUI_APP_USES
  geometry kinematics device acquisition analysis storage model session report ui)
turmell_check_uses(gui_app ${TURMELL_GUI_APP_USES})
list(TRANSFORM TURMELL_GUI_APP_USES PREPEND Turmell::)
target_link_libraries(turmell_gui_app
  PUBLIC ${TURMELL_GUI_APP_USES} Qt6::Widgets Qt6::Concurrent Qt6::PrintSupport)

add_executable(turmell main.cpp)
turmell_target_settings(turmell)
target_link_libraries(turmell PRIVATE Turmell::gui_app)
