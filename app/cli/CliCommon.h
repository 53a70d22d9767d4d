#pragma once

#include <Eigen/Core>
#include <QCommandLineParser>
#include <QJsonArray>
#include <QString>
#include <QStringList>
#include <optional>

// Shared plumbing of the turmell-cli subcommands: strict parsing of numbers, one-line errors on
// stderr, JSON helpers. Exit codes: 0 success, 1 the input data could not be used, 2 usage error.
namespace turmell::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitDataError = 1;
inline constexpr int kExitUsage = 2;

// Prints "turmell-cli <command>: <message>" as one line on stderr.
void printError(const QString& command, const QString& message);

// Prints text to stdout as UTF-8.
void printOut(const QString& text);
void printOut(const QByteArray& bytes);

// A finite number, or no value. Accepts the C locale's notation only ("1.5", "-2e3").
std::optional<double> parseNumber(const QString& text);

// "MIN:MAX" with MIN ≤ MAX, finite numbers.
std::optional<std::pair<double, double>> parseRange(const QString& text);

// Parses `arguments` (arguments[0] is the command's display name) with `parser`, adding
// --help. Returns an exit code when the caller should stop (help printed: kExitOk; bad options:
// kExitUsage, after printing the one-line error), otherwise nothing.
std::optional<int> parseOrExit(QCommandLineParser& parser, const QStringList& arguments,
                               const QString& command);

QJsonArray toJson(const Eigen::Vector3d& v);
QJsonArray toJson(const Eigen::Matrix<double, 6, 1>& v);

}  // namespace turmell::cli
