#pragma once

#include <cstdint>
#include <vector>

#include "turmell/protocol/WireProtocol.h"

// Host-side frame building: the same WireProtocol.h code the firmware runs, returning wire bytes
// (COBS, CRC-32C and delimiter included). A simulator that uses these produces exactly the
// firmware's bytes for the same payloads.
namespace turmell::protocol {

std::vector<std::uint8_t> encodeFrame(std::uint16_t bootId, std::uint16_t sequence,
                                      const SamplePayload& payload);
std::vector<std::uint8_t> encodeFrame(std::uint16_t bootId, std::uint16_t sequence,
                                      const StatusPayload& payload);
std::vector<std::uint8_t> encodeFrame(std::uint16_t bootId, std::uint16_t sequence,
                                      const IdentifyPayload& payload);
std::vector<std::uint8_t> encodeFrame(std::uint16_t bootId, std::uint16_t sequence,
                                      const ReplyPayload& payload);
std::vector<std::uint8_t> encodeFrame(std::uint16_t bootId, std::uint16_t sequence,
                                      const CalibrationPayload& payload);

// Wire bytes of a host command; empty for an unknown command.
std::vector<std::uint8_t> encodeCommand(const CommandPayload& command);
// A command without a calibration block (value used by SetRate and SetFilterAlpha).
CommandPayload makeCommand(Command command, std::uint8_t token, std::uint16_t value = 0);
CommandPayload makeWriteCalibration(std::uint8_t token, const CalibrationBlock& block);

// The wire bytes of any finished payload (n bytes in a buffer with room for n + kCrcBytes).
std::vector<std::uint8_t> sealPayload(std::uint8_t* payload, std::size_t n);

}  // namespace turmell::protocol
