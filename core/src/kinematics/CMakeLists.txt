turmell_add_area(kinematics USES geometry PUBLIC_LIBS Qt6::Core)
target_sources(turmell_kinematics PRIVATE
  ${PROJECT_SOURCE_DIR}/core/include/turmell/kinematics/Twist.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/kinematics/Anthropometry.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/kinematics/AnkleModel.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/kinematics/Workspace.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/kinematics/Mirror.h
  Twist.cpp
  Anthropometry.cpp
  AnkleModel.cpp
  Workspace.cpp
  Mirror.cpp)
