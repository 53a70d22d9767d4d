# The serial transport is private to the area (its header shows no QSerialPort type).
turmell_add_area(acquisition USES io geometry kinematics protocol device PRIVATE_LIBS Qt6::SerialPort)
target_sources(turmell_acquisition PRIVATE
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/AcquisitionLog.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/MovementScript.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/SimulatedDevice.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/Pipeline.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/CrossCheckInput.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/JerkTrigger.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/RawStreamFile.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/Transport.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/SimulatedTransport.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/ReplayTransport.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/SerialTransport.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/Recorder.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/DeviceLink.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/acquisition/SteadyReading.h
  AcquisitionLog.cpp
  MovementScript.cpp
  SimulatedDevice.cpp
  Pipeline.cpp
  JerkTrigger.cpp
  RawStreamFile.cpp
  Transport.cpp
  SimulatedTransport.cpp
  ReplayTransport.cpp
  SerialWorker.h
  SerialTransport.cpp
  Recorder.cpp
  DeviceLink.cpp
  SteadyReading.cpp)
