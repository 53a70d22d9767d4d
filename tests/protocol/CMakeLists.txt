turmell_add_test(protocol_tests
  SOURCES
    CrcTest.cpp
    CobsTest.cpp
    PayloadTest.cpp
    DecoderTest.cpp
    DecoderChunkingTest.cpp
    StreamBuilder.h
    CrcDistance.h
  LIBS Turmell::core)

# By hand: the weight-5 check over the largest frame (docs/protocol.md).
add_executable(protocol_crc_distance CrcDistanceTool.cpp CrcDistance.h)
turmell_target_settings(protocol_crc_distance)
target_include_directories(protocol_crc_distance PRIVATE "${PROJECT_SOURCE_DIR}/core/include")

add_subdirectory(fuzz)
