#pragma once

#include <QString>
#include <optional>

// Where the clinical records live: an SQLite file (the embedded default) or a PostgreSQL server
// shared by several workstations.
namespace turmell::storage {

enum class Backend { Sqlite, Postgres };

struct DatabaseConfig {
  Backend backend = Backend::Sqlite;

  // SQLite: the database file.
  QString sqlitePath;

  // PostgreSQL: libpq-style settings. `pgSchema` (optional) is created if missing and put first
  // on the search path, so that several Turmell databases (or test runs) can share one server
  // database.
  QString pgHost = QStringLiteral("127.0.0.1");
  int pgPort = 5432;
  QString pgDatabase;
  QString pgUser;
  QString pgPassword;
  QString pgSchema;
  // TLS (libpq's sslmode and sslrootcert). A clinic server is reached over the network with
  // patient data on the wire: the default verifies the server's certificate and its name
  // (verify-full) against the authority in `pgSslRootCert` (empty: libpq's default,
  // ~/.postgresql/root.crt). disable, allow, prefer, require and verify-ca are accepted when set
  // explicitly (docs/security.md, "The clinic server").
  QString pgSslMode = QStringLiteral("verify-full");
  QString pgSslRootCert;

  // Who is writing, for the audit log ("examiner name", "turmell-cli capture"). Empty: the
  // operating-system user name. The audit log adds the signed-in account (below), the
  // operating-system user and the host to it (Database::actor).
  QString actor;
  // The signed-in account and its role (storage/Accounts.h, actAs); empty: none.
  QString account;
  QString accountRole;

  // A human-readable description for messages (never contains the password).
  QString describe() const;

  // PostgreSQL: the options for QSqlDatabase::setConnectOptions of Qt's QPSQL driver (libpq
  // settings separated by ';'): the connect timeout and the TLS settings above. Every QPSQL
  // connection of the product and its tests takes them.
  QString postgresConnectOptions() const;

  // An SQLite file at `path`.
  static DatabaseConfig sqlite(const QString& path);

  // Parses the value of a --database option: "postgresql:host=H port=P dbname=D user=U
  // password=W [schema=S] [sslmode=M] [sslrootcert=FILE]" (also "pg:") selects PostgreSQL;
  // anything else is an SQLite path.
  // Returns no value (and sets `error`) for a malformed PostgreSQL setting.
  static std::optional<DatabaseConfig> fromString(const QString& text, QString* error = nullptr);

  // Parses libpq-style "key=value key=value" settings into a PostgreSQL configuration.
  static std::optional<DatabaseConfig> postgres(const QString& settings, QString* error = nullptr);

  // The default SQLite file in the platform's data location: <data>/Turmell/turmell.sqlite,
  // the same for the app and turmell-cli.
  static QString defaultSqlitePath();
};

}  // namespace turmell::storage
