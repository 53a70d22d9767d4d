#include "turmell/storage/DatabaseConfig.h"

#include <QDir>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QStringList>

#include "turmell/Version.h"

namespace turmell::storage {

QString DatabaseConfig::describe() const {
  if (backend == Backend::Sqlite) return sqlitePath;
  QString d =
      QStringLiteral("postgresql://%1@%2:%3/%4").arg(pgUser, pgHost).arg(pgPort).arg(pgDatabase);
  if (!pgSchema.isEmpty()) d += QStringLiteral(" (schema %1)").arg(pgSchema);
  if (pgSslMode != QLatin1String("verify-full"))
    d += QStringLiteral(" (sslmode=%1)").arg(pgSslMode);
  return d;
}

namespace {

// A libpq conninfo value, quoted ('…' with \ and ' escaped) so that blanks are kept.
QString conninfoValue(QString value) {
  value.replace(QLatin1Char('\\'), QStringLiteral("\\\\"));
  value.replace(QLatin1Char('\''), QStringLiteral("\\'"));
  return QStringLiteral("'%1'").arg(value);
}

}  // namespace

QString DatabaseConfig::postgresConnectOptions() const {
  QStringList options{QStringLiteral("connect_timeout=10"),
                      QStringLiteral("sslmode=%1").arg(pgSslMode)};
  if (!pgSslRootCert.isEmpty())
    options << QStringLiteral("sslrootcert=%1").arg(conninfoValue(pgSslRootCert));
  return options.join(QLatin1Char(';'));
}

DatabaseConfig DatabaseConfig::sqlite(const QString& path) {
  DatabaseConfig c;
  c.backend = Backend::Sqlite;
  c.sqlitePath = path;
  return c;
}

std::optional<DatabaseConfig> DatabaseConfig::postgres(const QString& settings, QString* error) {
  DatabaseConfig c;
  c.backend = Backend::Postgres;
  // key=value pairs separated by blanks; values may be single-quoted.
  static const QRegularExpression pair(
      QStringLiteral(R"(\s*([A-Za-z_]+)\s*=\s*('(?:[^'\\]|\\.)*'|\S*))"));
  qsizetype pos = 0;
  const QString text = settings.trimmed();
  while (pos < text.size()) {
    const auto m = pair.match(text, pos, QRegularExpression::NormalMatch,
                              QRegularExpression::AnchorAtOffsetMatchOption);
    if (!m.hasMatch() || m.capturedLength() == 0) {
      if (error)
        *error = QStringLiteral("malformed PostgreSQL setting at \"%1\"").arg(text.mid(pos));
      return std::nullopt;
    }
    const QString key = m.captured(1).toLower();
    QString value = m.captured(2);
    if (value.startsWith(QLatin1Char('\''))) {
      value = value.mid(1, value.size() - 2);
      value.replace(QStringLiteral("\\'"), QStringLiteral("'"));
      value.replace(QStringLiteral("\\\\"), QStringLiteral("\\"));
    }
    if (key == QLatin1String("host")) {
      c.pgHost = value;
    } else if (key == QLatin1String("port")) {
      bool ok = false;
      c.pgPort = value.toInt(&ok);
      if (!ok || c.pgPort <= 0 || c.pgPort > 65535) {
        if (error) *error = QStringLiteral("PostgreSQL port \"%1\" is not a port").arg(value);
        return std::nullopt;
      }
    } else if (key == QLatin1String("dbname")) {
      c.pgDatabase = value;
    } else if (key == QLatin1String("user")) {
      c.pgUser = value;
    } else if (key == QLatin1String("password")) {
      c.pgPassword = value;
    } else if (key == QLatin1String("schema")) {
      c.pgSchema = value;
    } else if (key == QLatin1String("sslmode")) {
      static const QStringList modes{QStringLiteral("disable"),   QStringLiteral("allow"),
                                     QStringLiteral("prefer"),    QStringLiteral("require"),
                                     QStringLiteral("verify-ca"), QStringLiteral("verify-full")};
      if (!modes.contains(value)) {
        if (error)
          *error = QStringLiteral("PostgreSQL sslmode \"%1\" is not one of %2")
                       .arg(value, modes.join(QStringLiteral(", ")));
        return std::nullopt;
      }
      c.pgSslMode = value;
    } else if (key == QLatin1String("sslrootcert")) {
      // Qt's PostgreSQL driver separates its options with ';' (QSqlDatabase::setConnectOptions).
      if (value.contains(QLatin1Char(';'))) {
        if (error)
          *error = QStringLiteral("PostgreSQL sslrootcert \"%1\" must not contain ';'").arg(value);
        return std::nullopt;
      }
      c.pgSslRootCert = value;
    } else {
      if (error) *error = QStringLiteral("unknown PostgreSQL setting \"%1\"").arg(key);
      return std::nullopt;
    }
    pos = m.capturedEnd();
  }
  if (c.pgDatabase.isEmpty()) {
    if (error) *error = QStringLiteral("PostgreSQL settings lack dbname=");
    return std::nullopt;
  }
  static const QRegularExpression identifier(QStringLiteral("^[a-z_][a-z0-9_]*$"));
  if (!c.pgSchema.isEmpty() && !identifier.match(c.pgSchema).hasMatch()) {
    if (error)
      *error = QStringLiteral("PostgreSQL schema \"%1\" must be a lower-case identifier")
                   .arg(c.pgSchema);
    return std::nullopt;
  }
  return c;
}

std::optional<DatabaseConfig> DatabaseConfig::fromString(const QString& text, QString* error) {
  for (const char* prefix : {"postgresql:", "postgres:", "pg:"}) {
    if (text.startsWith(QLatin1String(prefix)))
      return postgres(text.mid(qsizetype(qstrlen(prefix))), error);
  }
  if (text.trimmed().isEmpty()) {
    if (error) *error = QStringLiteral("empty database path");
    return std::nullopt;
  }
  return sqlite(text);
}

QString DatabaseConfig::defaultSqlitePath() {
  // The platform's data location, under the product's name rather than the executable's, so
  // that the app and turmell-cli share one file (~/.local/share/Turmell/turmell.sqlite,
  // %LOCALAPPDATA%/Turmell/turmell.sqlite, ~/Library/Application Support/Turmell/...).
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
  return QDir(dir).filePath(QLatin1String(kApplicationName) + QStringLiteral("/turmell.sqlite"));
}

}  // namespace turmell::storage
