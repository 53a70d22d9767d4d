turmell_add_test(device_tests
  SOURCES
    DeviceProfileTest.cpp
    EwmaTest.cpp
    TrilaterationTest.cpp
    PoseEstimatorTest.cpp
    ConditioningTest.cpp
    Table4Test.cpp
    ImuOrientationTest.cpp
    DeviceTestUtil.h
  LIBS Turmell::core)
# PoseEstimatorTest checks the area's private cost functor (core/src/device/WireResiduals.h).
target_include_directories(device_tests PRIVATE "${PROJECT_SOURCE_DIR}/core/src")

# Issue 8: the sensor calibration fit, its file format, the home and IMU checks, the EEPROM block.
turmell_add_test(device_calibration_tests
  SOURCES SensorCalibrationTest.cpp
  LIBS Turmell::core)
