# avr-gcc cross toolchain for the ATmega2560 (Arduino Mega 2560), Debian packages gcc-avr,
# binutils-avr and avr-libc.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR avr)
set(CMAKE_C_COMPILER avr-gcc)
set(CMAKE_CXX_COMPILER avr-g++)
set(CMAKE_ASM_COMPILER avr-gcc)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(TURMELL_AVR_MCU atmega2560)
set(TURMELL_AVR_FLAGS "-mmcu=${TURMELL_AVR_MCU} -ffunction-sections -fdata-sections")
set(CMAKE_C_FLAGS_INIT "${TURMELL_AVR_FLAGS} -std=gnu11")
set(CMAKE_CXX_FLAGS_INIT
    "${TURMELL_AVR_FLAGS} -std=gnu++14 -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${TURMELL_AVR_FLAGS} -x assembler-with-cpp")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-mmcu=${TURMELL_AVR_MCU} -Wl,--gc-sections")
set(CMAKE_C_FLAGS_MINSIZEREL_INIT "-Os")
set(CMAKE_CXX_FLAGS_MINSIZEREL_INIT "-Os")
set(CMAKE_C_FLAGS_RELEASE_INIT "-O2")
set(CMAKE_CXX_FLAGS_RELEASE_INIT "-O2")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
