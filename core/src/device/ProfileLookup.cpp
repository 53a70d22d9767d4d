#include "turmell/device/ProfileLookup.h"

#include <QDir>
#include <QFileInfo>

#include "turmell/io/InstalledData.h"

namespace turmell::device {

bool namesAProfileFile(const QString& pathOrName) {
  return pathOrName.contains(QLatin1Char('/')) || pathOrName.endsWith(QLatin1String(".json")) ||
         QFileInfo::exists(pathOrName);
}

std::variant<DeviceProfile, QString> findDeviceProfile(const QString& pathOrName) {
  if (namesAProfileFile(pathOrName)) return loadDeviceProfile(pathOrName);
  const QString file =
      io::locateInstalledData(QStringLiteral("devices/%1.json").arg(pathOrName), /*xdg=*/true);
  if (!file.isEmpty()) return loadDeviceProfile(file);
  const QStringList names = installedDeviceProfileNames();
  return QStringLiteral("no device profile file or installed profile named \"%1\" (%2)")
      .arg(pathOrName, names.isEmpty()
                           ? QStringLiteral("no profiles are installed")
                           : QStringLiteral("installed: %1").arg(names.join(QStringLiteral(", "))));
}

QStringList installedDeviceProfileNames() {
  QStringList names;
  for (const QString& folder : io::installedDataFolders(QStringLiteral("devices"))) {
    for (const QFileInfo& f : QDir(folder).entryInfoList({QStringLiteral("*.json")}, QDir::Files))
      names << f.completeBaseName();
  }
  names.sort();
  names.removeDuplicates();
  return names;
}

}  // namespace turmell::device
