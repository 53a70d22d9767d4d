#pragma once

#include <QString>

class QWidget;

namespace turmell::app {

// The save dialog of every export: Qt's own on every platform (and offscreen in tests), object
// name "reportExportDialog", the file name `stem` + "." + `suffix` proposed, `filter` the one
// name filter. Returns the chosen path, or empty when cancelled.
QString askSavePath(QWidget* parent, const QString& title, const QString& filter,
                    const QString& suffix, const QString& stem);

// The file name proposed for an export of a session: "<identifier>-<side>-session-<id>" and
// "-<what>" when given; a pseudonymised file's name names no patient either:
// "session-<id>-<what>-pseudonymised".
QString sessionFileStem(const QString& identifier, const QString& side, qint64 sessionId,
                        const QString& what = {}, bool pseudonymised = false);

// The open dialog of an existing file the user picks (a model, a backup): Qt's own, object name
// `objectName`, `filter` the name filters. Returns the chosen path, or empty when cancelled.
QString askOpenPath(QWidget* parent, const QString& title, const QString& filter,
                    const QString& objectName);

}  // namespace turmell::app
