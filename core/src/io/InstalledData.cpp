#include "turmell/io/InstalledData.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

namespace turmell::io {

namespace {

QStringList searchRoots(bool xdg) {
  QStringList roots;
  const QString prefix = installedDataDir();
  if (!prefix.isEmpty()) roots << prefix;
  if (xdg) {
    for (const QString& dir :
         QStandardPaths::standardLocations(QStandardPaths::GenericDataLocation))
      roots << QDir(dir).filePath(QStringLiteral("turmell"));
  }
  roots.removeDuplicates();
  return roots;
}

}  // namespace

QString installedDataDir() {
  if (!QCoreApplication::instance()) return {};
  const QDir bin(QCoreApplication::applicationDirPath());
  if (bin.dirName() != QLatin1String("bin")) return {};
  const QString share = QDir::cleanPath(bin.filePath(QStringLiteral("../share/turmell")));
  return QFileInfo(share).isDir() ? share : QString();
}

QString locateInstalledData(const QString& relative, bool xdg) {
  for (const QString& root : searchRoots(xdg)) {
    const QString path = QDir(root).filePath(relative);
    if (QFileInfo(path).isFile()) return path;
  }
  return {};
}

QStringList installedDataFolders(const QString& relative) {
  QStringList folders;
  for (const QString& root : searchRoots(true)) {
    const QString path = QDir(root).filePath(relative);
    if (QFileInfo(path).isDir()) folders << path;
  }
  return folders;
}

}  // namespace turmell::io
