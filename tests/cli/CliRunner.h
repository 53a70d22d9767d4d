#pragma once

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QString>
#include <QStringList>

#include "TestPaths.h"

namespace turmell::test {

struct CliResult {
  int exitCode = -1;
  QByteArray out;
  QByteArray err;
  bool crashed = false;

  QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
  QString errLine() const { return QString::fromUtf8(err).trimmed(); }
};

// Runs turmell-cli with `args`, optional stdin, and waits up to `timeoutMs`.
inline CliResult runCli(const QStringList& args, const QByteArray& input = {},
                        int timeoutMs = 60000) {
  QProcess p;
  p.start(cliPath(), args);
  CliResult r;
  if (!p.waitForStarted(10000)) return r;
  if (!input.isEmpty()) p.write(input);
  p.closeWriteChannel();
  p.waitForFinished(timeoutMs);
  r.crashed = p.exitStatus() != QProcess::NormalExit;
  r.exitCode = p.exitCode();
  r.out = p.readAllStandardOutput();
  r.err = p.readAllStandardError();
  return r;
}

}  // namespace turmell::test
