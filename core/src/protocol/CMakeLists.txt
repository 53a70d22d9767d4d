turmell_add_area(protocol PUBLIC_LIBS Qt6::Core)
target_sources(turmell_protocol PRIVATE
  ${PROJECT_SOURCE_DIR}/core/include/turmell/protocol/WireProtocol.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/protocol/Framing.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/protocol/Decoder.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/protocol/Encoder.h
  ${PROJECT_SOURCE_DIR}/core/include/turmell/protocol/ProtocolLog.h
  Decoder.cpp
  Encoder.cpp
  ProtocolLog.cpp)
