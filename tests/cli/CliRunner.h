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
  bool timedOut = false;

  QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
  QString errLine() const { return QString::fromUtf8(err).trimmed(); }
};

// Runs turmell-cli with `args`, optional stdin, and waits up to `timeoutMs`. The limit only
// stops a hung command (it is no speed check: a sanitizer build on a loaded 2-core machine runs
// a whole demo session in minutes); a command that did not finish in it is killed and reported
// with exit code -1, `timedOut` and a line in `err`, never as a success.
inline CliResult runCli(const QStringList& args, const QByteArray& input = {},
                        int timeoutMs = 600000) {
  QProcess p;
  p.start(cliPath(), args);
  CliResult r;
  if (!p.waitForStarted(10000)) return r;
  if (!input.isEmpty()) p.write(input);
  p.closeWriteChannel();
  if (!p.waitForFinished(timeoutMs)) {
    p.kill();
    p.waitForFinished(10000);
    r.timedOut = true;
    r.crashed = true;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError() + QByteArray("\nturmell-cli did not finish within ") +
            QByteArray::number(timeoutMs) + " ms and was killed";
    return r;
  }
  r.crashed = p.exitStatus() != QProcess::NormalExit;
  r.exitCode = p.exitCode();
  r.out = p.readAllStandardOutput();
  r.err = p.readAllStandardError();
  return r;
}

}  // namespace turmell::test
