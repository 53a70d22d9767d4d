target_sources(turmell_core PRIVATE
  ${PROJECT_SOURCE_DIR}/core/include/turmell/protocol/WireProtocol.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/protocol/Decoder.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/protocol/Encoder.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/protocol/ProtocolLog.h
  Decoder.cpp
  Encoder.cpp
  ProtocolLog.cpp)
