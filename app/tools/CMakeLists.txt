# Build-time tools for the package (cmake/TurmellPackaging.cmake); not installed.
add_executable(turmell-render-icon RenderIcon.cpp)
turmell_target_settings(turmell-render-icon)
target_link_libraries(turmell-render-icon PRIVATE Qt6::Gui Qt6::Svg)
