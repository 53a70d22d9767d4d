target_sources(turmell_core PRIVATE
  ${PROJECT_SOURCE_DIR}/core/include/turmell/analysis/Poses.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/analysis/CircleFit.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/analysis/TwoAxisModel.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/analysis/AxisFit.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/analysis/Simulator.h
  AnalysisLog.h
  AnalysisLog.cpp
  Poses.cpp
  CircleFit.cpp
  TwoAxisModel.cpp
  AxisFit.cpp
  PoeSolver.h
  PoeSolver.cpp
  Simulator.cpp
  ${PROJECT_SOURCE_DIR}/core/include/turmell/analysis/CramerRao.h
  CramerRao.cpp)
