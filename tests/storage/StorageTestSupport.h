#pragma once

#include <gtest/gtest.h>

#include <QRandomGenerator>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QTemporaryDir>
#include <memory>

#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"

// Fixtures that run a test against both backends. PostgreSQL tests need TURMELL_TEST_PG (libpq
// settings, e.g. "host=127.0.0.1 port=5432 dbname=turmell_test user=turmell password=turmell",
// printed by tests/storage/start-postgres.sh); each test gets a schema of its own, dropped after.
namespace turmell::test {

inline constexpr const char* kPgVariable = "TURMELL_TEST_PG";

class BackendTest : public ::testing::TestWithParam<storage::Backend> {
 protected:
  void SetUp() override {
    if (GetParam() == storage::Backend::Postgres) {
      const QString settings = qEnvironmentVariable(kPgVariable);
      if (settings.isEmpty())
        GTEST_SKIP() << "PostgreSQL tests need " << kPgVariable
                     << " (run tests/storage/start-postgres.sh)";
      QString error;
      auto c = storage::DatabaseConfig::postgres(settings, &error);
      ASSERT_TRUE(c) << error.toStdString();
      m_config = *c;
      m_config.pgSchema = QStringLiteral("turmell_test_%1")
                              .arg(QRandomGenerator::global()->generate64() % 1000000000000ULL);
    } else {
      ASSERT_TRUE(m_dir.isValid());
      m_config = storage::DatabaseConfig::sqlite(m_dir.filePath(QStringLiteral("records.sqlite")));
    }
    m_config.actor = QStringLiteral("Test Examiner");
  }

  void TearDown() override {
    if (GetParam() != storage::Backend::Postgres || m_config.pgSchema.isEmpty()) return;
    {
      QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), QStringLiteral("drop"));
      db.setHostName(m_config.pgHost);
      db.setPort(m_config.pgPort);
      db.setDatabaseName(m_config.pgDatabase);
      db.setUserName(m_config.pgUser);
      db.setPassword(m_config.pgPassword);
      db.setConnectOptions(m_config.postgresConnectOptions());
      if (db.open()) {
        QSqlQuery q(db);
        q.exec(QStringLiteral("DROP SCHEMA IF EXISTS %1 CASCADE").arg(m_config.pgSchema));
      }
      db.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("drop"));
  }

  std::unique_ptr<storage::Database> open(storage::OpenReport* report = nullptr) {
    storage::OpenReport local;
    auto db = storage::Database::open(m_config, report ? report : &local);
    return db;
  }

  std::unique_ptr<storage::Database> openOrFail() {
    storage::OpenReport report;
    auto db = storage::Database::open(m_config, &report);
    EXPECT_TRUE(db) << report.message.toStdString();
    return db;
  }

  QTemporaryDir m_dir;
  storage::DatabaseConfig m_config;
};

inline std::string backendName(const ::testing::TestParamInfo<storage::Backend>& info) {
  return info.param == storage::Backend::Sqlite ? "Sqlite" : "Postgres";
}

#define TURMELL_BOTH_BACKENDS(Suite)                                                 \
  INSTANTIATE_TEST_SUITE_P(Backends, Suite,                                          \
                           ::testing::Values(::turmell::storage::Backend::Sqlite,    \
                                             ::turmell::storage::Backend::Postgres), \
                           ::turmell::test::backendName)

inline storage::Patient samplePatient(const QString& identifier, const QString& name) {
  storage::Patient p;
  p.identifier = identifier;
  p.name = name;
  p.birthDate = QDate(1980, 5, 17);
  p.sex = storage::Sex::Female;
  p.height_mm = 1712.5;
  p.weight_kg = 64.25;
  p.notes = QStringLiteral("right ankle sprain 2019");
  return p;
}

// A synthetic raw sample whose every field is derived from `seq`.
inline storage::RawSample syntheticSample(qint64 seq, qint64 hostTime_ms) {
  storage::RawSample s;
  s.deviceSequence = seq;
  s.deviceTime_us = 1000000 + seq * 5000;
  s.hostTime_ms = hostTime_ms;
  for (int i = 0; i < 7; ++i)
    s.counts[static_cast<std::size_t>(i)] = static_cast<qint32>((seq * 7 + i) % 1024);
  s.imu1Accel_mps2 = Eigen::Vector3d(0.01 * double(seq % 100), -9.81, 0.25);
  s.imu1Gyro_dps = Eigen::Vector3d(1.5, -2.5, 0.125 * double(seq % 8));
  s.imu2Accel_mps2 = Eigen::Vector3d(-0.5, 9.5, 1.0 / 3.0);
  s.imu2Gyro_dps = Eigen::Vector3d(double(seq % 17), 0.0, -3.75);
  s.rawFrame = QByteArray::number(seq, 16).rightJustified(8, '0') + QByteArray("\x00\xff\x7e", 3);
  return s;
}

}  // namespace turmell::test
