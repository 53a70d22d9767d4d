#pragma once

#include <QString>
#include <QStringList>
#include <variant>

#include "turmell/device/DeviceProfile.h"

namespace turmell::device {

// The device profile that a `--device` value names: a JSON file when the value is a path that
// exists, contains a '/' or ends in ".json"; otherwise the name of an installed profile,
// `<share/turmell>/devices/<name>.json` (see turmell/io/InstalledData.h). A message naming the
// problem (and the installed names) when neither gives a valid profile.
std::variant<DeviceProfile, QString> findDeviceProfile(const QString& pathOrName);

// Whether findDeviceProfile reads `pathOrName` as a file (rather than an installed name): the
// rule above. A command that writes the profile back needs a file.
bool namesAProfileFile(const QString& pathOrName);

// The names of the installed device profiles, sorted, without duplicates.
QStringList installedDeviceProfileNames();

}  // namespace turmell::device
