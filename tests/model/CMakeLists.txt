# The Qt item models over the clinical records, checked by QAbstractItemModelTester (Qt Test).
if(TARGET Qt6::Test)
  turmell_add_test(model_tests SOURCES RecordModelsTest.cpp
    LIBS Turmell::core Qt6::Test)
  target_include_directories(model_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/storage")
endif()
