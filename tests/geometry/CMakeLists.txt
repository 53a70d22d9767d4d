turmell_add_test(geometry_tests SOURCES LineTest.cpp LIBS Turmell::core)
