# Prints the image's flash and RAM use against the ATmega2560's (256 KiB flash of which the
# bootloader keeps 8 KiB; 8 KiB SRAM).
execute_process(COMMAND avr-size "${ELF}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "avr-size failed on ${ELF}")
endif()
string(REGEX MATCH "\n *([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" _ "${out}")
math(EXPR flash "${CMAKE_MATCH_1} + ${CMAKE_MATCH_2}")
math(EXPR ram "${CMAKE_MATCH_2} + ${CMAKE_MATCH_3}")
math(EXPR flash_permille "${flash} * 1000 / 253952")
math(EXPR ram_permille "${ram} * 1000 / 8192")
message("turmell-firmware: flash ${flash} of 253952 bytes (${flash_permille} per mille), "
        "RAM ${ram} of 8192 bytes (${ram_permille} per mille) before stack")
