turmell_add_area(device USES io geometry kinematics protocol PRIVATE_LIBS Ceres::ceres)
target_sources(turmell_device PRIVATE
  ${PROJECT_SOURCE_DIR}/core/include/turmell/device/DeviceProfile.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/device/Ewma.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/device/Trilateration.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/device/PoseEstimator.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/device/Conditioning.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/device/NoiseStudy.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/device/SensorCalibration.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/device/ProfileLookup.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/device/ImuOrientation.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/device/ImuCrossCheck.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/device/WireRepair.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/device/SlipReframe.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/device/AnalysisUse.h
  DeviceLog.h
  DeviceLog.cpp
  DeviceProfile.cpp
  Trilateration.cpp
  PoseGeometry.cpp
  PoseEstimator.cpp
  WireResiduals.h
  Conditioning.cpp
  NoiseStudy.cpp
  SensorCalibration.cpp
  ProfileLookup.cpp
  ImuOrientation.cpp
  ImuCrossCheck.cpp
  WireRepair.cpp
  SlipReframe.cpp
  AnalysisUse.cpp)

# The prototype's profile travels inside the library (:/devices/prototype.json), so that the app
# and the CLI work without any file.
qt_add_resources(turmell_device turmell_device_profiles
  PREFIX /devices
  BASE ${PROJECT_SOURCE_DIR}/resources/devices
  FILES ${PROJECT_SOURCE_DIR}/resources/devices/prototype.json)
