#pragma once

#include <QStringList>

// One function per turmell-cli subcommand. Each receives its own arguments with the command
// name first and returns the process exit code (see CliCommon.h).
namespace turmell::cli {

int runFk(const QStringList& arguments);
int runWorkspace(const QStringList& arguments);

}  // namespace turmell::cli
