# Clinical records: SQLite (embedded default) and PostgreSQL through Qt SQL; SQLite's C API only
# for the online backup; account passwords through libsodium's Argon2id (storage/Accounts.h).
turmell_add_area(storage USES io device PUBLIC_LIBS Qt6::Sql)
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
target_link_libraries(turmell_storage PRIVATE SQLite::SQLite3 PkgConfig::SODIUM)
target_sources(turmell_storage PRIVATE
  ${PROJECT_SOURCE_DIR}/core/include/turmell/storage/Accounts.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/storage/AuditLog.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/storage/Backup.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/storage/CalibrationInUse.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/storage/CaptureWriter.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/storage/ClinicalRecords.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/storage/ContentCheck.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/storage/ServerRoles.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/storage/Database.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/storage/DatabaseConfig.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/storage/Pseudonym.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/storage/Records.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/storage/SearchText.h
  Accounts.cpp
  AuditLog.cpp
  Backup.cpp
  CalibrationInUse.cpp
  CaptureLease.cpp
  CaptureLease.h
  CaptureWriter.cpp
  ClinicalRecords.cpp
  RecordRows.h
  RecordsDevices.cpp
  RecordsPatients.cpp
  RecordsResults.cpp
  RecordsSessions.cpp
  RecordsTrials.cpp
  ContentCheck.cpp
  ServerRoles.cpp
  Database.cpp
  DatabaseConfig.cpp
  Pseudonym.cpp
  Records.cpp
  Schema.cpp
  SchemaAudit.cpp
  SchemaSteps.cpp
  SchemaSteps.h
  Schema.h
  SearchText.cpp
  SqlUtil.h)
