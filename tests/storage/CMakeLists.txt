# The storage suite. Tests parametrised over both backends run the PostgreSQL half when
# TURMELL_TEST_PG is set (see start-postgres.sh) and skip it, naming the variable, otherwise.
add_executable(storage_crash_writer CrashWriterMain.cpp StorageTestSupport.h)
turmell_target_settings(storage_crash_writer)
target_link_libraries(storage_crash_writer PRIVATE Turmell::core GTest::gtest)

turmell_add_test(storage_tests
  SOURCES StorageTestSupport.h DatabaseOpenTest.cpp RecordsTest.cpp AuditTest.cpp
          CaptureWriterTest.cpp CrashTest.cpp DiskFullTest.cpp BackupTest.cpp MigrationTest.cpp
          ResultsSchemaTest.cpp
          CalibrationStorageTest.cpp ContentCheckTest.cpp AccountsTest.cpp ServerRoleTest.cpp
  LIBS Turmell::core
  TIMEOUT 600)
add_dependencies(storage_tests storage_crash_writer)
target_compile_definitions(storage_tests PRIVATE
  TURMELL_CRASH_WRITER_PATH="$<TARGET_FILE:storage_crash_writer>")

# Writes the frozen databases of every earlier schema (tests/data/storage/); run by hand.
add_executable(storage_make_frozen MakeFrozenDatabases.cpp)
turmell_target_settings(storage_make_frozen)
target_link_libraries(storage_make_frozen PRIVATE Turmell::core)
target_include_directories(storage_make_frozen PRIVATE "${PROJECT_SOURCE_DIR}/core/src")
