turmell_add_test(ui_tests GUI SOURCES MainWindowSmokeTest.cpp LIBS Turmell::ui Qt6::Test)
