turmell_add_test(device_tests
  SOURCES
    DeviceProfileTest.cpp
    EwmaTest.cpp
    TrilaterationTest.cpp
    DeviceTestUtil.h
  LIBS Turmell::core)
