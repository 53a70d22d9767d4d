turmell_add_test(protocol_tests
  SOURCES
    CrcTest.cpp
    CobsTest.cpp
    PayloadTest.cpp
    DecoderTest.cpp
    DecoderChunkingTest.cpp
    StreamBuilder.h
  LIBS Turmell::core)

add_subdirectory(fuzz)
