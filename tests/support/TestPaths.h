#pragma once

#include <QString>

// Where tests find their inputs: compile definitions set by tests/support/CMakeLists.txt.
namespace turmell::test {

inline QString dataPath(const QString& relative) {
  return QStringLiteral(TURMELL_TEST_DATA_DIR "/") + relative;
}

inline QString cliPath() { return QStringLiteral(TURMELL_CLI_PATH); }

inline QString sourcePath(const QString& relative) {
  return QStringLiteral(TURMELL_SOURCE_DIR "/") + relative;
}

}  // namespace turmell::test
