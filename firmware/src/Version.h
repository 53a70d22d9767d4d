#pragma once

#include <stdint.h>

namespace turmell {
namespace firmware {

constexpr uint8_t kFirmwareVersionMajor = 0;
constexpr uint8_t kFirmwareVersionMinor = 1;
constexpr uint8_t kFirmwareVersionPatch = 0;

}  // namespace firmware
}  // namespace turmell
