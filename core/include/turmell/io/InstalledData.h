#pragma once

#include <QString>
#include <QStringList>

// Where an installed Turmell keeps its data files (translations, device profiles): the
// `share/turmell` folder beside the program's own `bin` folder (/usr/share/turmell for the
// Debian package, wherever the prefix is), then the XDG data folders (~/.local/share/turmell,
// /usr/local/share/turmell, /usr/share/turmell). Programs run from a build tree find nothing
// there and use the copies embedded in the libraries.
namespace turmell::io {

// The share/turmell folder of the running program's installation prefix ("" when the program
// does not run from an installation).
QString installedDataDir();

// The first existing `<folder>/<relative>` among installedDataDir() and, when `xdg` is true,
// the XDG data folders' `turmell/` subfolders; "" when there is none.
QString locateInstalledData(const QString& relative, bool xdg);

// Every folder `<folder>/<relative>` that exists among the same places, in that order.
QStringList installedDataFolders(const QString& relative);

}  // namespace turmell::io
