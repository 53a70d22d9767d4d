#pragma once

// The Turmell-Meter wire protocol: the one definition shared by the firmware (avr-gcc 5.4,
// C++14, no standard library) and turmell_core (C++20). Plain C++14 on purpose: <stdint.h>,
// <stddef.h>, <string.h>, no STL, no exceptions, no allocation.
//
// On the wire every frame is COBS(payload ‖ CRC-32C(payload), little-endian) followed by one
// 0x00 delimiter, so a receiver resynchronises at the next 0x00 after any corruption. All
// multi-byte fields are little-endian. Device frames start with a 5-byte header (type, boot id,
// sequence); host commands with 2 bytes (type, token). Layout, budget and rationale:
// docs/protocol.md.

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "turmell/protocol/Framing.h"

namespace turmell {
namespace protocol {

// ---------------------------------------------------------------------------------------------
// Constants

constexpr uint8_t kProtocolVersion = 1;

constexpr uint8_t kChannelCount = 7;  // draw-wire potentiometers: A1 A2 A3 B1 B2 C1 C2
constexpr uint8_t kImuCount = 2;      // 0: shank base (0x68), 1: foot platform (0x69)
constexpr uint8_t kImuBaseAddress = 0x68;
constexpr uint8_t kImuPlatformAddress = 0x69;
constexpr uint8_t kAdcBits = 10;
constexpr uint16_t kAdcMaxCount = 1023;

// EWMA outputs are sent in 1/64 count (count × 64 fits 16 bits for a 10-bit ADC).
constexpr uint8_t kEwmaFractionBits = 6;
// The filter weight α = alpha_q8 / 256, alpha_q8 in [1, 256] (256: no filtering).
constexpr uint8_t kAlphaFractionBits = 8;
constexpr uint16_t kAlphaQ8Min = 1;
constexpr uint16_t kAlphaQ8Max = 256;
constexpr uint16_t kDefaultAlphaQ8 = 64;

constexpr uint16_t kMinRate_hz = 10;
constexpr uint16_t kMaxRate_hz = 400;  // sustained with both IMUs: docs/protocol.md
constexpr uint16_t kDefaultRate_hz = 200;

// MPU-6050 at its power-on full scales (±2 g, ±250 °/s), which the firmware keeps.
constexpr uint16_t kAccelCountsPerG = 16384;
constexpr uint16_t kGyroCountsPerDps_x10 = 1310;  // 131 LSB per °/s

constexpr uint16_t kBatteryNotWired_mV = 0xFFFF;

constexpr uint8_t kDelimiter = 0x00;
constexpr size_t kCrcBytes = 4;
constexpr size_t kDeviceHeaderBytes = 5;
constexpr size_t kCommandHeaderBytes = 2;
// Payload ‖ CRC never exceeds 254 bytes, so COBS adds exactly one byte to every frame.
constexpr size_t kMaxPayloadBytes = 250;
constexpr size_t kMaxWireBytes = kMaxPayloadBytes + kCrcBytes + 2;  // + COBS code + delimiter

// ---------------------------------------------------------------------------------------------
// Frame and command identifiers

enum class FrameType : uint8_t {
  Sample = 0x10,
  Status = 0x11,
  Identify = 0x12,
  Reply = 0x13,
  Calibration = 0x14,
};

enum class Command : uint8_t {
  Identify = 0x01,          // -> Identify frame
  StartStreaming = 0x02,    // -> Reply
  StopStreaming = 0x03,     // -> Reply
  SetRate = 0x04,           // u16 rate_hz -> Reply
  SetFilterAlpha = 0x05,    // u16 alpha_q8 -> Reply
  ReadCalibration = 0x06,   // -> Calibration frame
  WriteCalibration = 0x07,  // calibration block -> Reply
  GetStatus = 0x08,         // -> Status frame
};

enum class CommandResult : uint8_t {
  Ok = 0,
  UnknownCommand = 1,
  BadLength = 2,
  BadArgument = 3,
  BadCalibration = 4,  // version byte or checksum of a written block is wrong
  EepromError = 5,     // read-back after write differs
};

// Sample flags.
constexpr uint8_t kSampleImuBaseValid = 0x01;
constexpr uint8_t kSampleImuPlatformValid = 0x02;
constexpr uint8_t kSampleImuBiasApplied = 0x04;

// Status flags.
constexpr uint8_t kStatusStreaming = 0x01;
constexpr uint8_t kStatusImuBasePresent = 0x02;
constexpr uint8_t kStatusImuPlatformPresent = 0x04;
constexpr uint8_t kStatusCalibrationValid = 0x08;
constexpr uint8_t kStatusBatteryWired = 0x10;

// ---------------------------------------------------------------------------------------------
// Payloads (host-order values; the wire order is fixed by the encode/parse functions below)

struct FrameHeader {
  FrameType type;
  uint16_t bootId;    // EEPROM boot counter: changes at every reset of the Mega
  uint16_t sequence;  // frames built since boot, all types, wraps 65535 -> 0
};

struct ImuReading {
  int16_t accel[3];  // counts, kAccelCountsPerG per g, bias subtracted when flagged
  int16_t gyro[3];   // counts, 131 per °/s
};

struct SamplePayload {
  uint32_t deviceTime_us;  // micros() at the sampling tick; wraps after 2^32 µs (71.6 min)
  uint8_t flags;           // kSample*
  uint16_t raw_counts[kChannelCount];
  uint16_t ewma_q6[kChannelCount];  // EWMA of raw_counts, in 1/64 count
  ImuReading imu[kImuCount];
};
constexpr size_t kSamplePayloadBytes = kDeviceHeaderBytes + 4 + 1 + 2 * 7 + 2 * 7 + 2 * 12;

struct StatusPayload {
  uint32_t uptime_ms;
  uint32_t txOverflowFrames;  // frames built but not sent: transmit buffer full
  uint32_t droppedSamples;    // sampling ticks missed: processing overran the period
  uint16_t rxBadFrames;       // host frames with bad CRC, malformed or unknown
  uint16_t battery_mV;        // kBatteryNotWired_mV when not wired
  uint16_t rate_hz;
  uint16_t alpha_q8;
  uint16_t maxSampleTime_us;  // longest tick-to-queued time since the last status frame
  uint8_t flags;              // kStatus*
};
constexpr size_t kStatusPayloadBytes = kDeviceHeaderBytes + 4 + 4 + 4 + 2 * 5 + 1;

struct IdentifyPayload {
  uint8_t token;  // token of the Identify command, 0 for the announcement at boot
  uint8_t protocolVersion;
  uint8_t firmwareVersion[3];  // major, minor, patch
  uint32_t deviceSerial;       // from the calibration block; 0 when none is stored
  uint8_t channelCount;
  uint8_t imuCount;
  uint8_t adcBits;
  uint16_t maxRate_hz;
};
constexpr size_t kIdentifyPayloadBytes = kDeviceHeaderBytes + 1 + 1 + 3 + 4 + 1 + 1 + 1 + 2;

struct ReplyPayload {
  uint8_t token;
  Command command;
  CommandResult result;
};
constexpr size_t kReplyPayloadBytes = kDeviceHeaderBytes + 3;

// Calibration kept in EEPROM (eq. 41 with a zero offset: l = offset + (m − zero) / scale).
struct ChannelCalibration {
  float offset_mm;          // d_i: length at m = zero_counts
  float scale_countsPerMm;  // s_i
  float zero_counts;        // m0 (0 in the paper's eq. 41)
};

struct ImuBias {
  int16_t accel[3];  // counts subtracted from the accelerometer
  int16_t gyro[3];   // counts subtracted from the gyroscope
};

struct CalibrationBlock {
  uint32_t deviceSerial;
  ChannelCalibration channel[kChannelCount];
  ImuBias imuBias[kImuCount];
};
constexpr uint8_t kCalibrationLayoutVersion = 1;
// version u8 ‖ serial u32 ‖ 7 × 3 f32 ‖ 2 × 6 i16 ‖ CRC-32C u32 of everything before it.
constexpr size_t kCalibrationBlockBytes = 1 + 4 + 7 * 12 + 2 * 12 + 4;

// EEPROM map (ATmega2560: 4096 bytes).
constexpr uint16_t kEepromBootCounterAddress = 0x000;  // u16
constexpr uint16_t kEepromCalibrationAddress = 0x010;  // kCalibrationBlockBytes

struct CalibrationPayload {
  uint8_t token;
  uint8_t valid;  // 1 when the stored block's version and checksum are right
  uint8_t block[kCalibrationBlockBytes];
};
constexpr size_t kCalibrationPayloadBytes = kDeviceHeaderBytes + 2 + kCalibrationBlockBytes;

struct CommandPayload {
  Command command;
  uint8_t token;                                // echoed in the reply, chosen by the host
  uint16_t value;                               // SetRate, SetFilterAlpha
  uint8_t calibration[kCalibrationBlockBytes];  // WriteCalibration
};

// Wire length of a command's payload (before CRC), 0 for an unknown command.
inline size_t commandPayloadBytes(Command c) {
  switch (c) {
    case Command::SetRate:
    case Command::SetFilterAlpha:
      return kCommandHeaderBytes + 2;
    case Command::WriteCalibration:
      return kCommandHeaderBytes + kCalibrationBlockBytes;
    case Command::Identify:
    case Command::StartStreaming:
    case Command::StopStreaming:
    case Command::ReadCalibration:
    case Command::GetStatus:
      return kCommandHeaderBytes;
  }
  return 0;
}

// ---------------------------------------------------------------------------------------------
// Sealing: payload -> wire bytes

// Turns `payload` (n bytes, buffer with room for n + kCrcBytes) into wire bytes: appends the
// CRC, COBS-encodes into `wire` and adds the delimiter. Returns the wire length, or 0 when n is
// 0 or larger than kMaxPayloadBytes, or `capacity` is below n + kCrcBytes + 2.
inline size_t sealFrame(uint8_t* payload, size_t n, uint8_t* wire, size_t capacity) {
  if (n == 0 || n > kMaxPayloadBytes || capacity < n + kCrcBytes + 2) return 0;
  const uint32_t crc = crc32c(payload, n);
  ByteWriter w = makeWriter(payload + n, kCrcBytes);
  w.u32(crc);
  const size_t encoded = cobsEncode(payload, n + kCrcBytes, wire);
  wire[encoded] = kDelimiter;
  return encoded + 1;
}

// ---------------------------------------------------------------------------------------------
// Device frames: encoders (firmware and simulator) and parsers (host). Parsers take the payload
// without CRC (as FrameAccumulator gives it) and return false unless the length is exact.

inline void writeHeader(ByteWriter& w, const FrameHeader& h) {
  w.u8(static_cast<uint8_t>(h.type));
  w.u16(h.bootId);
  w.u16(h.sequence);
}

inline bool parseHeader(const uint8_t* p, size_t n, FrameHeader* h) {
  if (n < kDeviceHeaderBytes) return false;
  ByteReader r = makeReader(p, n);
  h->type = static_cast<FrameType>(r.u8());
  h->bootId = r.u16();
  h->sequence = r.u16();
  return true;
}

inline void writeImu(ByteWriter& w, const ImuReading& m) {
  for (int a = 0; a < 3; ++a) w.i16(m.accel[a]);
  for (int a = 0; a < 3; ++a) w.i16(m.gyro[a]);
}

inline void readImu(ByteReader& r, ImuReading* m) {
  for (int a = 0; a < 3; ++a) m->accel[a] = r.i16();
  for (int a = 0; a < 3; ++a) m->gyro[a] = r.i16();
}

// Payload writers: fill `buf` (capacity ≥ payload bytes + kCrcBytes); return payload length.
inline size_t writeSample(uint8_t* buf, uint16_t bootId, uint16_t sequence,
                          const SamplePayload& s) {
  ByteWriter w = makeWriter(buf, kSamplePayloadBytes);
  const FrameHeader h = {FrameType::Sample, bootId, sequence};
  writeHeader(w, h);
  w.u32(s.deviceTime_us);
  w.u8(s.flags);
  for (uint8_t c = 0; c < kChannelCount; ++c) w.u16(s.raw_counts[c]);
  for (uint8_t c = 0; c < kChannelCount; ++c) w.u16(s.ewma_q6[c]);
  for (uint8_t i = 0; i < kImuCount; ++i) writeImu(w, s.imu[i]);
  return w.size;
}

inline size_t writeStatus(uint8_t* buf, uint16_t bootId, uint16_t sequence,
                          const StatusPayload& s) {
  ByteWriter w = makeWriter(buf, kStatusPayloadBytes);
  const FrameHeader h = {FrameType::Status, bootId, sequence};
  writeHeader(w, h);
  w.u32(s.uptime_ms);
  w.u32(s.txOverflowFrames);
  w.u32(s.droppedSamples);
  w.u16(s.rxBadFrames);
  w.u16(s.battery_mV);
  w.u16(s.rate_hz);
  w.u16(s.alpha_q8);
  w.u16(s.maxSampleTime_us);
  w.u8(s.flags);
  return w.size;
}

inline size_t writeIdentify(uint8_t* buf, uint16_t bootId, uint16_t sequence,
                            const IdentifyPayload& s) {
  ByteWriter w = makeWriter(buf, kIdentifyPayloadBytes);
  const FrameHeader h = {FrameType::Identify, bootId, sequence};
  writeHeader(w, h);
  w.u8(s.token);
  w.u8(s.protocolVersion);
  w.bytes(s.firmwareVersion, 3);
  w.u32(s.deviceSerial);
  w.u8(s.channelCount);
  w.u8(s.imuCount);
  w.u8(s.adcBits);
  w.u16(s.maxRate_hz);
  return w.size;
}

inline size_t writeReply(uint8_t* buf, uint16_t bootId, uint16_t sequence, const ReplyPayload& s) {
  ByteWriter w = makeWriter(buf, kReplyPayloadBytes);
  const FrameHeader h = {FrameType::Reply, bootId, sequence};
  writeHeader(w, h);
  w.u8(s.token);
  w.u8(static_cast<uint8_t>(s.command));
  w.u8(static_cast<uint8_t>(s.result));
  return w.size;
}

inline size_t writeCalibration(uint8_t* buf, uint16_t bootId, uint16_t sequence,
                               const CalibrationPayload& s) {
  ByteWriter w = makeWriter(buf, kCalibrationPayloadBytes);
  const FrameHeader h = {FrameType::Calibration, bootId, sequence};
  writeHeader(w, h);
  w.u8(s.token);
  w.u8(s.valid);
  w.bytes(s.block, kCalibrationBlockBytes);
  return w.size;
}

inline bool parseSample(const uint8_t* p, size_t n, SamplePayload* s) {
  if (n != kSamplePayloadBytes) return false;
  ByteReader r = makeReader(p + kDeviceHeaderBytes, n - kDeviceHeaderBytes);
  s->deviceTime_us = r.u32();
  s->flags = r.u8();
  for (uint8_t c = 0; c < kChannelCount; ++c) s->raw_counts[c] = r.u16();
  for (uint8_t c = 0; c < kChannelCount; ++c) s->ewma_q6[c] = r.u16();
  for (uint8_t i = 0; i < kImuCount; ++i) readImu(r, &s->imu[i]);
  return r.exhausted();
}

inline bool parseStatus(const uint8_t* p, size_t n, StatusPayload* s) {
  if (n != kStatusPayloadBytes) return false;
  ByteReader r = makeReader(p + kDeviceHeaderBytes, n - kDeviceHeaderBytes);
  s->uptime_ms = r.u32();
  s->txOverflowFrames = r.u32();
  s->droppedSamples = r.u32();
  s->rxBadFrames = r.u16();
  s->battery_mV = r.u16();
  s->rate_hz = r.u16();
  s->alpha_q8 = r.u16();
  s->maxSampleTime_us = r.u16();
  s->flags = r.u8();
  return r.exhausted();
}

inline bool parseIdentify(const uint8_t* p, size_t n, IdentifyPayload* s) {
  if (n != kIdentifyPayloadBytes) return false;
  ByteReader r = makeReader(p + kDeviceHeaderBytes, n - kDeviceHeaderBytes);
  s->token = r.u8();
  s->protocolVersion = r.u8();
  r.bytes(s->firmwareVersion, 3);
  s->deviceSerial = r.u32();
  s->channelCount = r.u8();
  s->imuCount = r.u8();
  s->adcBits = r.u8();
  s->maxRate_hz = r.u16();
  return r.exhausted();
}

inline bool parseReply(const uint8_t* p, size_t n, ReplyPayload* s) {
  if (n != kReplyPayloadBytes) return false;
  ByteReader r = makeReader(p + kDeviceHeaderBytes, n - kDeviceHeaderBytes);
  s->token = r.u8();
  s->command = static_cast<Command>(r.u8());
  s->result = static_cast<CommandResult>(r.u8());
  return r.exhausted();
}

inline bool parseCalibration(const uint8_t* p, size_t n, CalibrationPayload* s) {
  if (n != kCalibrationPayloadBytes) return false;
  ByteReader r = makeReader(p + kDeviceHeaderBytes, n - kDeviceHeaderBytes);
  s->token = r.u8();
  s->valid = r.u8();
  r.bytes(s->block, kCalibrationBlockBytes);
  return r.exhausted();
}

// ---------------------------------------------------------------------------------------------
// Calibration block (EEPROM image)

// Writes the version byte, fields and checksum into out[kCalibrationBlockBytes].
inline void encodeCalibrationBlock(const CalibrationBlock& c, uint8_t* out) {
  ByteWriter w = makeWriter(out, kCalibrationBlockBytes);
  w.u8(kCalibrationLayoutVersion);
  w.u32(c.deviceSerial);
  for (uint8_t i = 0; i < kChannelCount; ++i) {
    w.f32(c.channel[i].offset_mm);
    w.f32(c.channel[i].scale_countsPerMm);
    w.f32(c.channel[i].zero_counts);
  }
  for (uint8_t i = 0; i < kImuCount; ++i) {
    for (int a = 0; a < 3; ++a) w.i16(c.imuBias[i].accel[a]);
    for (int a = 0; a < 3; ++a) w.i16(c.imuBias[i].gyro[a]);
  }
  w.u32(crc32c(out, kCalibrationBlockBytes - kCrcBytes));
}

enum class CalibrationCheck : uint8_t { Ok, BadVersion, BadChecksum };

// Checks in[kCalibrationBlockBytes] and, when Ok, fills *c.
inline CalibrationCheck decodeCalibrationBlock(const uint8_t* in, CalibrationBlock* c) {
  ByteReader r = makeReader(in, kCalibrationBlockBytes);
  if (r.u8() != kCalibrationLayoutVersion) return CalibrationCheck::BadVersion;
  c->deviceSerial = r.u32();
  for (uint8_t i = 0; i < kChannelCount; ++i) {
    c->channel[i].offset_mm = r.f32();
    c->channel[i].scale_countsPerMm = r.f32();
    c->channel[i].zero_counts = r.f32();
  }
  for (uint8_t i = 0; i < kImuCount; ++i) {
    for (int a = 0; a < 3; ++a) c->imuBias[i].accel[a] = r.i16();
    for (int a = 0; a < 3; ++a) c->imuBias[i].gyro[a] = r.i16();
  }
  const uint32_t stored = r.u32();
  if (stored != crc32c(in, kCalibrationBlockBytes - kCrcBytes)) {
    return CalibrationCheck::BadChecksum;
  }
  return CalibrationCheck::Ok;
}

// ---------------------------------------------------------------------------------------------
// Host commands

// Fills `buf` (capacity ≥ commandPayloadBytes(c.command) + kCrcBytes); returns the payload
// length, 0 for an unknown command.
inline size_t writeCommand(uint8_t* buf, const CommandPayload& c) {
  const size_t n = commandPayloadBytes(c.command);
  if (n == 0) return 0;
  ByteWriter w = makeWriter(buf, n);
  w.u8(static_cast<uint8_t>(c.command));
  w.u8(c.token);
  if (c.command == Command::SetRate || c.command == Command::SetFilterAlpha) w.u16(c.value);
  if (c.command == Command::WriteCalibration) w.bytes(c.calibration, kCalibrationBlockBytes);
  return w.size;
}

// Parses a command payload (CRC already checked and removed).
inline CommandResult parseCommand(const uint8_t* p, size_t n, CommandPayload* c) {
  if (n < kCommandHeaderBytes) return CommandResult::BadLength;
  ByteReader r = makeReader(p, n);
  c->command = static_cast<Command>(r.u8());
  c->token = r.u8();
  c->value = 0;
  const size_t expected = commandPayloadBytes(c->command);
  if (expected == 0) return CommandResult::UnknownCommand;
  if (n != expected) return CommandResult::BadLength;
  if (c->command == Command::SetRate || c->command == Command::SetFilterAlpha) {
    c->value = r.u16();
  }
  if (c->command == Command::WriteCalibration) r.bytes(c->calibration, kCalibrationBlockBytes);
  return CommandResult::Ok;
}

// ---------------------------------------------------------------------------------------------
// Receiving: byte-at-a-time frame accumulator (used by the firmware for commands and by the
// host decoder for device frames)

enum class FrameStatus : uint8_t {
  Ok,          // COBS valid, CRC right (the payload may still fail its type's parser)
  BadCrc,      // COBS valid, CRC wrong
  Malformed,   // not valid COBS, shorter than a CRC plus one byte, or longer than kCapacity
  Incomplete,  // bytes without a delimiter at the end of the input (host decoder only)
};

enum class PushEvent : uint8_t {
  None,       // byte stored, frame not finished
  Idle,       // a delimiter with no bytes before it (filler between frames)
  FrameDone,  // a delimiter ended a frame: see status(), payload(), payloadSize(), wireSize()
};

template <size_t kCapacity>
class FrameAccumulator {
 public:
  PushEvent push(uint8_t byte) {
    if (byte != kDelimiter) {
      if (m_size < kCapacity) {
        m_buffer[m_size++] = byte;
      } else {
        m_overflow = true;
      }
      ++m_pending;
      return PushEvent::None;
    }
    if (m_pending == 0) return PushEvent::Idle;
    m_wireSize = m_pending + 1;
    m_status = finish();
    m_size = 0;
    m_pending = 0;
    m_overflow = false;
    return PushEvent::FrameDone;
  }

  FrameStatus status() const { return m_status; }
  // Decoded payload without its CRC; valid until the next push() after FrameDone.
  const uint8_t* payload() const { return m_buffer; }
  size_t payloadSize() const { return m_payloadSize; }
  // Bytes of the finished frame on the wire, delimiter included.
  size_t wireSize() const { return m_wireSize; }
  // Bytes received since the last delimiter.
  size_t pendingBytes() const { return m_pending; }

  void reset() {
    m_size = 0;
    m_pending = 0;
    m_overflow = false;
  }

 private:
  FrameStatus finish() {
    m_payloadSize = 0;
    if (m_overflow) return FrameStatus::Malformed;
    size_t decoded = 0;
    if (!cobsDecode(m_buffer, m_size, m_buffer, &decoded)) return FrameStatus::Malformed;
    if (decoded < kCrcBytes + 1) return FrameStatus::Malformed;
    const size_t n = decoded - kCrcBytes;
    ByteReader r = makeReader(m_buffer + n, kCrcBytes);
    if (r.u32() != crc32c(m_buffer, n)) return FrameStatus::BadCrc;
    m_payloadSize = n;
    return FrameStatus::Ok;
  }

  uint8_t m_buffer[kCapacity];
  size_t m_size = 0;
  size_t m_pending = 0;
  size_t m_payloadSize = 0;
  size_t m_wireSize = 0;
  bool m_overflow = false;
  FrameStatus m_status = FrameStatus::Ok;
};

// Room for the longest legal frame between delimiters.
constexpr size_t kMaxEncodedBytes = kMaxWireBytes - 1;

}  // namespace protocol
}  // namespace turmell
