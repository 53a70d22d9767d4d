#pragma once

#include <Eigen/Core>
#include <QCommandLineParser>
#include <QJsonArray>
#include <QString>
#include <QStringList>
#include <initializer_list>
#include <optional>

#include "turmell/device/DeviceProfile.h"
#include "turmell/kinematics/Anthropometry.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/DatabaseConfig.h"

// Shared plumbing of the turmell-cli subcommands: strict parsing of numbers, one-line errors on
// stderr, JSON helpers. Exit codes: 0 success, 1 the input data could not be used, 2 usage error.
namespace turmell::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitDataError = 1;
inline constexpr int kExitUsage = 2;

// Prints "turmell-cli <command>: <message>" as one line on stderr.
void printError(const QString& command, const QString& message);

// Prints text to stdout as UTF-8. A failed or short write (a full disk, /dev/full) is kept and
// reported by standardOutputError(); nothing more is written after it.
void printOut(const QString& text);
void printOut(const QByteArray& bytes);

// The one-line message of the first failed write to standard output (after flushing it), or
// nothing. main() turns it into exit code 1.
std::optional<QString> standardOutputError();

// A finite number, or no value. Accepts the C locale's notation only ("1.5", "-2e3").
std::optional<double> parseNumber(const QString& text);

// "MIN:MAX" with MIN ≤ MAX, finite numbers.
std::optional<std::pair<double, double>> parseRange(const QString& text);

// Parses `arguments` (arguments[0] is the command's display name) with `parser`, adding
// --help. Returns an exit code when the caller should stop (help printed: kExitOk; bad options:
// kExitUsage, after printing the one-line error), otherwise nothing.
std::optional<int> parseOrExit(QCommandLineParser& parser, const QStringList& arguments,
                               const QString& command);

// parseOrExit for commands that take options only: any positional argument is a usage error
// ("unexpected argument "x"").
std::optional<int> parseOptionsOrExit(QCommandLineParser& parser, const QStringList& arguments,
                                      const QString& command);

// A usage error ("--name VALUE is required", VALUE the option's value name) unless every option
// is set.
std::optional<int> requireOptions(const QCommandLineParser& parser,
                                  std::initializer_list<const QCommandLineOption*> options,
                                  const QString& command);

// The anthropometry of a "--anthropometry FILE" option: the default values when the option is not
// set, else the file's (kinematics::loadAnthropometry). On a bad file prints its message and
// returns kExitDataError.
std::optional<int> anthropometryOption(const QCommandLineParser& parser,
                                       const QCommandLineOption& option, const QString& command,
                                       kinematics::Anthropometry* anthropometry);

// The device profile of a "--device FILE" option: the built-in prototype when the option is not
// set, else the file's (device::loadDeviceProfile, whose message names the file and what is wrong
// with it). On a bad file prints that message and returns kExitDataError.
// The "--device NAME|FILE" option with the help every command gives: an installed profile's
// name (listed) or a JSON file, the built-in prototype by default; `purpose` ("its sensor ids",
// …) says what the command takes from it.
QCommandLineOption deviceOptionSpec(const QString& purpose = {});

std::optional<int> deviceProfileOption(const QCommandLineParser& parser,
                                       const QCommandLineOption& option, const QString& command,
                                       device::DeviceProfile* profile);

// Whether a command opens only a database that is already there, or may create it.
enum class DatabaseFile { MustExist, MayBeCreated };

// The settings of a "--database DB" option: DB, or the default SQLite file when the option is not
// set. A value that is neither prints "--database: <why>" and returns kExitUsage; an SQLite file
// that must exist and does not prints "<file> does not exist" and returns kExitDataError.
std::optional<int> databaseOption(const QCommandLineParser& parser,
                                  const QCommandLineOption& option, const QString& command,
                                  DatabaseFile file, storage::DatabaseConfig* config);

// The id of a "--session ID" option (set): a positive integer, else prints
// "--session "X" is not a session id" and returns kExitUsage.
std::optional<int> sessionOption(const QCommandLineParser& parser, const QCommandLineOption& option,
                                 const QString& command, qint64* sessionId);

QJsonArray toJson(const Eigen::Vector3d& v);
QJsonArray toJson(const Eigen::Matrix<double, 6, 1>& v);

// The patient a "--patient ID" option names: the clinic's identifier first, else a number taken
// as the record id. No value, and *error the one-line message, when there is none.
std::optional<storage::Patient> findPatient(storage::ClinicalRecords& records, const QString& who,
                                            QString* error);

}  // namespace turmell::cli
