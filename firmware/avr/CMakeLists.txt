# The ATmega2560 image, cross-built by the top-level project as an external project (target
# `firmware`) with cmake/AvrToolchain.cmake. Compiles the Debian Arduino core directly (no IDE).
cmake_minimum_required(VERSION 3.25)
project(TurmellFirmware LANGUAGES C CXX ASM)

set(TURMELL_SOURCE_DIR "" CACHE PATH "Root of the Turmell source tree")
set(TURMELL_ARDUINO_DIR "/usr/share/arduino/hardware/arduino/avr" CACHE PATH
    "Arduino AVR core (Debian package arduino-core-avr)")
set(TURMELL_FIRMWARE_BAUD 1000000 CACHE STRING "Serial baud rate (500000 or 1000000)")
set(TURMELL_BATTERY_CHANNEL "" CACHE STRING "ADC channel of the battery divider; empty: not wired")
set(TURMELL_BATTERY_DIVIDER 3 CACHE STRING "Battery divider ratio (Vbat / Vadc)")

set(core_dir "${TURMELL_ARDUINO_DIR}/cores/arduino")
set(variant_dir "${TURMELL_ARDUINO_DIR}/variants/mega")
if(NOT EXISTS "${core_dir}/Arduino.h")
  message(FATAL_ERROR "Arduino core not found in ${core_dir}: install arduino-core-avr")
endif()

file(GLOB core_sources "${core_dir}/*.c" "${core_dir}/*.cpp" "${core_dir}/*.S")
add_library(arduino_core STATIC ${core_sources})
# Not SYSTEM: avr-gcc wraps system headers in extern "C", which breaks the C++ core headers.
target_include_directories(arduino_core PUBLIC "${core_dir}" "${variant_dir}")
target_compile_definitions(arduino_core PUBLIC
  F_CPU=16000000L ARDUINO=10819 ARDUINO_AVR_MEGA2560 ARDUINO_ARCH_AVR
  # avr-libc lacks DECIMAL_DIG, which the core's WString.cpp uses.
  DECIMAL_DIG=__DECIMAL_DIG__)
target_compile_options(arduino_core PRIVATE -w)

# The sketch is C++: compile a copy with a .cpp name.
configure_file("${TURMELL_SOURCE_DIR}/firmware/turmell-firmware/turmell-firmware.ino"
               "${CMAKE_CURRENT_BINARY_DIR}/turmell-firmware.ino.cpp" COPYONLY)

add_executable(turmell-firmware
  "${CMAKE_CURRENT_BINARY_DIR}/turmell-firmware.ino.cpp"
  "${TURMELL_SOURCE_DIR}/firmware/src/Firmware.cpp"
  "${TURMELL_SOURCE_DIR}/firmware/src/Mpu6050.cpp"
  AvrBoard.cpp
  Twi.cpp
  Uart.cpp)
set_target_properties(turmell-firmware PROPERTIES SUFFIX ".elf")
target_include_directories(turmell-firmware PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}"
  "${TURMELL_SOURCE_DIR}/firmware/src"
  "${TURMELL_SOURCE_DIR}/core/include")
target_compile_definitions(turmell-firmware PRIVATE TURMELL_FIRMWARE_BAUD=${TURMELL_FIRMWARE_BAUD}UL)
if(NOT TURMELL_BATTERY_CHANNEL STREQUAL "")
  target_compile_definitions(turmell-firmware PRIVATE
    TURMELL_BATTERY_CHANNEL=${TURMELL_BATTERY_CHANNEL}
    TURMELL_BATTERY_DIVIDER=${TURMELL_BATTERY_DIVIDER})
endif()
target_compile_options(turmell-firmware PRIVATE -Wall -Wextra)
target_link_libraries(turmell-firmware PRIVATE arduino_core)

add_custom_command(TARGET turmell-firmware POST_BUILD
  COMMAND avr-objcopy -O ihex -R .eeprom $<TARGET_FILE:turmell-firmware>
          "${CMAKE_CURRENT_BINARY_DIR}/turmell-firmware.hex"
  COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:turmell-firmware>
          -P "${CMAKE_CURRENT_SOURCE_DIR}/ReportSize.cmake"
  BYPRODUCTS "${CMAKE_CURRENT_BINARY_DIR}/turmell-firmware.hex"
  VERBATIM)
