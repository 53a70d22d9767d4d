#include "turmell/protocol/Encoder.h"

#include <array>

namespace turmell::protocol {

namespace {

using PayloadBuffer = std::array<std::uint8_t, kMaxPayloadBytes + kCrcBytes>;

}  // namespace

std::vector<std::uint8_t> sealPayload(std::uint8_t* payload, std::size_t n) {
  std::vector<std::uint8_t> wire(kMaxWireBytes);
  const std::size_t size = sealFrame(payload, n, wire.data(), wire.size());
  wire.resize(size);
  return wire;
}

std::vector<std::uint8_t> encodeFrame(std::uint16_t bootId, std::uint16_t sequence,
                                      const SamplePayload& payload) {
  PayloadBuffer buf;
  return sealPayload(buf.data(), writeSample(buf.data(), bootId, sequence, payload));
}

std::vector<std::uint8_t> encodeFrame(std::uint16_t bootId, std::uint16_t sequence,
                                      const StatusPayload& payload) {
  PayloadBuffer buf;
  return sealPayload(buf.data(), writeStatus(buf.data(), bootId, sequence, payload));
}

std::vector<std::uint8_t> encodeFrame(std::uint16_t bootId, std::uint16_t sequence,
                                      const IdentifyPayload& payload) {
  PayloadBuffer buf;
  return sealPayload(buf.data(), writeIdentify(buf.data(), bootId, sequence, payload));
}

std::vector<std::uint8_t> encodeFrame(std::uint16_t bootId, std::uint16_t sequence,
                                      const ReplyPayload& payload) {
  PayloadBuffer buf;
  return sealPayload(buf.data(), writeReply(buf.data(), bootId, sequence, payload));
}

std::vector<std::uint8_t> encodeFrame(std::uint16_t bootId, std::uint16_t sequence,
                                      const CalibrationPayload& payload) {
  PayloadBuffer buf;
  return sealPayload(buf.data(), writeCalibration(buf.data(), bootId, sequence, payload));
}

std::vector<std::uint8_t> encodeCommand(const CommandPayload& command) {
  PayloadBuffer buf;
  const std::size_t n = writeCommand(buf.data(), command);
  if (n == 0) return {};
  return sealPayload(buf.data(), n);
}

CommandPayload makeCommand(Command command, std::uint8_t token, std::uint16_t value) {
  CommandPayload c{};
  c.command = command;
  c.token = token;
  c.value = value;
  return c;
}

CommandPayload makeWriteCalibration(std::uint8_t token, const CalibrationBlock& block) {
  CommandPayload c = makeCommand(Command::WriteCalibration, token);
  encodeCalibrationBlock(block, c.calibration);
  return c;
}

}  // namespace turmell::protocol
