add_executable(turmell main.cpp)
turmell_target_settings(turmell)
target_link_libraries(turmell PRIVATE Turmell::ui Qt6::Widgets)
