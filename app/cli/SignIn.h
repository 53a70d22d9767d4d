#pragma once

#include <QByteArray>
#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QString>
#include <optional>

#include "turmell/storage/Accounts.h"
#include "turmell/storage/Database.h"

// Who runs a turmell-cli command that reads or changes clinical data (issue 18,
// storage/Accounts.h). Passwords come from a file (or a file descriptor: /dev/fd/N, '-' for
// standard input) or a prompt on the terminal, never from the command line, where every user of
// the machine could read them (ps, /proc).
namespace turmell::cli {

struct SignInOptions {
  QCommandLineOption user;
  QCommandLineOption passwordFile;
};

// --user NAME and --password-file FILE, with their help.
SignInOptions signInOptionSpecs();

// A password: the first line of `file` ('-': standard input) when it is set, else asked for on
// the terminal without echo (twice when `confirm`). A file others may read is refused, as ssh
// refuses such a key. No value, and *error one line, when there is none.
std::optional<QByteArray> readSecret(const QString& file, const QString& prompt, bool confirm,
                                     QString* error);

// Signs the command in on `db` as --user (or, without it, as a demo database's single user, or
// as nobody on a database without accounts) and checks that its role allows `needed`. From then
// on `db` records the account in the audit log. Returns the exit code to stop with (after its
// one-line message): kExitUsage when a database with accounts gets no --user, kExitDataError for
// a wrong name or password, a disabled account or a role that may not do this. `*mode` (if
// given) receives the database's access mode.
std::optional<int> signIn(const QCommandLineParser& parser, const SignInOptions& options,
                          storage::Database& db, const QString& command, storage::Permission needed,
                          storage::AccessMode* mode = nullptr);

// The access mode of `db`, or exit kExitDataError after the message.
std::optional<int> accessModeOf(storage::Database& db, const QString& command,
                                storage::AccessMode* mode);

}  // namespace turmell::cli
