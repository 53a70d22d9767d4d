# The Turmell-Meter firmware.
#
# turmell_firmware_logic: the firmware's plain C++ logic (src/) and an in-memory board (host/),
#   compiled for the host. Host tests and the simulated device link it, so the simulator sends
#   exactly the firmware's bytes.
# firmware: the ATmega2560 image turmell-firmware.elf/.hex, cross-built with avr-gcc over the
#   Debian Arduino core by the separate CMake project in avr/ (its own toolchain file).

add_library(turmell_firmware_logic STATIC
  src/Board.h
  src/Ewma.h
  src/Firmware.h
  src/Firmware.cpp
  src/Mpu6050.h
  src/Mpu6050.cpp
  src/SampleTimer.h
  src/Version.h
  host/HostBoard.h
  host/HostBoard.cpp)
add_library(Turmell::firmware_logic ALIAS turmell_firmware_logic)
turmell_target_settings(turmell_firmware_logic)
target_include_directories(turmell_firmware_logic PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}/src"
  "${CMAKE_CURRENT_SOURCE_DIR}/host"
  "${PROJECT_SOURCE_DIR}/core/include")

# The AVR image.
if(TURMELL_BUILD_FIRMWARE)
  find_program(TURMELL_AVR_GCC avr-gcc)
  find_program(TURMELL_AVR_GXX avr-g++)
  find_program(TURMELL_AVR_OBJCOPY avr-objcopy)
  find_file(TURMELL_AVR_LIBC_IO avr/io.h PATHS /usr/lib/avr/include NO_DEFAULT_PATH)
  set(TURMELL_ARDUINO_DIR "/usr/share/arduino/hardware/arduino/avr" CACHE PATH
      "Arduino AVR core (Debian package arduino-core-avr)")
  if(NOT TURMELL_AVR_GCC OR NOT TURMELL_AVR_GXX OR NOT TURMELL_AVR_OBJCOPY)
    message(FATAL_ERROR
      "TURMELL_BUILD_FIRMWARE is ON but avr-gcc/avr-g++/avr-objcopy were not found. Install the "
      "Debian packages gcc-avr binutils-avr avr-libc arduino-core-avr, or configure with "
      "-DTURMELL_BUILD_FIRMWARE=OFF.")
  endif()
  if(NOT TURMELL_AVR_LIBC_IO)
    message(FATAL_ERROR "TURMELL_BUILD_FIRMWARE is ON but avr-libc is missing: install the "
                        "Debian package avr-libc, or configure with -DTURMELL_BUILD_FIRMWARE=OFF.")
  endif()
  if(NOT EXISTS "${TURMELL_ARDUINO_DIR}/cores/arduino/Arduino.h")
    message(FATAL_ERROR "TURMELL_BUILD_FIRMWARE is ON but the Arduino core is missing in "
                        "${TURMELL_ARDUINO_DIR}: install the Debian package arduino-core-avr, or "
                        "configure with -DTURMELL_BUILD_FIRMWARE=OFF.")
  endif()

  include(ExternalProject)
  set(TURMELL_FIRMWARE_DIR "${CMAKE_CURRENT_BINARY_DIR}/avr")
  set(TURMELL_FIRMWARE_ELF "${TURMELL_FIRMWARE_DIR}/turmell-firmware.elf" CACHE INTERNAL
      "The cross-built firmware image")
  ExternalProject_Add(firmware
    SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/avr"
    BINARY_DIR "${TURMELL_FIRMWARE_DIR}"
    CMAKE_ARGS
      -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/cmake/AvrToolchain.cmake
      -DCMAKE_BUILD_TYPE=Release
      -DTURMELL_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DTURMELL_ARDUINO_DIR=${TURMELL_ARDUINO_DIR}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    BUILD_BYPRODUCTS "${TURMELL_FIRMWARE_ELF}" "${TURMELL_FIRMWARE_DIR}/turmell-firmware.hex"
    USES_TERMINAL_BUILD ON)
else()
  message(WARNING "TURMELL_BUILD_FIRMWARE is OFF: the firmware image and its simulated "
                  "end-to-end test are not built.")
endif()
