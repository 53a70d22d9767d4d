turmell_add_area(session USES kinematics protocol device acquisition analysis storage)
target_sources(turmell_session PRIVATE
  ${PROJECT_SOURCE_DIR}/core/include/turmell/session/SessionAnalysis.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/session/TrialImuCheck.h
  TrialImuCheck.cpp
  ${PROJECT_SOURCE_DIR}/core/include/turmell/session/DemoSession.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/session/SampleRecords.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/session/DeviceCalibration.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/session/SessionWorkspace.h
  SessionLog.h
  SessionAnalysis.cpp
  DemoSession.cpp
  SampleRecords.cpp
  ${PROJECT_SOURCE_DIR}/core/include/turmell/session/TrialKinds.h
  TrialKinds.cpp
  DeviceCalibration.cpp
  ${PROJECT_SOURCE_DIR}/core/include/turmell/session/CalibrationProcedure.h
  CalibrationProcedure.cpp
  SessionWorkspace.cpp
  ${PROJECT_SOURCE_DIR}/core/include/turmell/session/PatientProgress.h
  PatientProgress.cpp)
