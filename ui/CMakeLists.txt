# turmell_ui: Qt Widgets, Qt3D and Qt Charts views on top of turmell_core. It computes nothing
# itself: every number it shows comes from the core.
add_library(turmell_ui STATIC)
add_library(Turmell::ui ALIAS turmell_ui)
turmell_target_settings(turmell_ui)

target_include_directories(turmell_ui
  PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")

target_link_libraries(turmell_ui
  PUBLIC Turmell::core Qt6::Widgets
  PRIVATE Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput Qt6::Charts Qt6::PrintSupport)

target_sources(turmell_ui PRIVATE
  include/turmell/ui/MainWindow.h
  src/MainWindow.cpp)
