turmell_add_test(acquisition_tests
  SOURCES
    AcquisitionTestUtil.h
    SimulatedDeviceTest.cpp
    SimulatedCalibrationTest.cpp
    PipelineTest.cpp
    JerkTriggerTest.cpp
    RawStreamFileTest.cpp
    TransportTest.cpp
  LIBS Turmell::core
  TIMEOUT 600)

# Serial transport over socat pseudo-terminals (skipped without socat).
turmell_add_test(acquisition_serial_tests
  SOURCES
    AcquisitionTestUtil.h
    PtyDevice.h
    SerialTransportTest.cpp
  LIBS Turmell::core Qt6::SerialPort
  TIMEOUT 300)

# The IMUs check the wires: injected slack, snag and base slip through the real data path; a
# named wire re-solved from the six others against the simulator's true poses.
turmell_add_test(acquisition_imu_tests
  SOURCES ImuCrossCheckTest.cpp WireRepairTest.cpp
  LIBS Turmell::core
  TIMEOUT 600)
