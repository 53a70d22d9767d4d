turmell_add_test(device_tests
  SOURCES
    DeviceProfileTest.cpp
    EwmaTest.cpp
    TrilaterationTest.cpp
    PoseEstimatorTest.cpp
    ConditioningTest.cpp
    Table4Test.cpp
    DeviceTestUtil.h
  LIBS Turmell::core)
