# Qt item models over the clinical records (QAbstractItemModel is Qt Core).
turmell_add_area(model USES storage)
target_sources(turmell_model PRIVATE
  ${PROJECT_SOURCE_DIR}/core/include/turmell/model/LocalFormat.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/model/PatientListModel.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/model/SessionListModel.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/model/TrialListModel.h
  PatientListModel.cpp
  SessionListModel.cpp
  TrialListModel.cpp)
