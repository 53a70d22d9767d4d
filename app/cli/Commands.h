#pragma once

#include <QStringList>

// One function per turmell-cli subcommand. Each receives its own arguments with the command
// name first and returns the process exit code (see CliCommon.h).
namespace turmell::cli {

int runFk(const QStringList& arguments);
int runWorkspace(const QStringList& arguments);
int runSimulate(const QStringList& arguments);
int runDecode(const QStringList& arguments);
int runRecord(const QStringList& arguments);
int runDevice(const QStringList& arguments);
int runTrilaterate(const QStringList& arguments);
int runFit(const QStringList& arguments);
int runCapture(const QStringList& arguments);
int runDb(const QStringList& arguments);
int runExport(const QStringList& arguments);
int runDemo(const QStringList& arguments);
int runReport(const QStringList& arguments);
int runProgress(const QStringList& arguments);
int runCalibrate(const QStringList& arguments);
int runAccount(const QStringList& arguments);

}  // namespace turmell::cli
