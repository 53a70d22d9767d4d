turmell_add_test(firmware_tests
  SOURCES
    EwmaTest.cpp
    FirmwareLogicTest.cpp
  LIBS Turmell::core Turmell::firmware_logic)

# The real image on simavr, when both the image and libsimavr are there.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(TURMELL_SIMAVR QUIET IMPORTED_TARGET simavr)
endif()
if(TURMELL_BUILD_FIRMWARE AND TARGET firmware AND TURMELL_SIMAVR_FOUND)
  turmell_add_test(firmware_simavr_tests
    SOURCES
      SimavrDevice.h
      SimavrDevice.cpp
      FirmwareSimavrTest.cpp
    LIBS Turmell::core Turmell::firmware_logic PkgConfig::TURMELL_SIMAVR elf
    TIMEOUT 600
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan-simavr.supp")
  target_compile_definitions(firmware_simavr_tests PRIVATE
    TURMELL_FIRMWARE_ELF="${TURMELL_FIRMWARE_ELF}")
  add_dependencies(firmware_simavr_tests firmware)
elseif(TURMELL_BUILD_FIRMWARE)
  message(WARNING "libsimavr not found (Debian: simavr libsimavr-dev libelf-dev): the "
                  "end-to-end test of the firmware image is not built.")
endif()
