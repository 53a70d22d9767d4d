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

#if defined(__AVR__)
#include <avr/pgmspace.h>
#endif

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
// CRC-32C (Castagnoli: reflected polynomial 0x82F63B78, init and final xor 0xFFFFFFFF; check
// value of "123456789" is 0xE3069283). Byte-wise table (1 KiB), kept in flash on the AVR, where
// it costs about 20 cycles a byte.

#if defined(__AVR__)
#define TURMELL_PROTOCOL_FLASH PROGMEM
inline uint32_t turmellCrcTableRead(const uint32_t* entry) { return pgm_read_dword(entry); }
#else
#define TURMELL_PROTOCOL_FLASH
inline uint32_t turmellCrcTableRead(const uint32_t* entry) { return *entry; }
#endif

inline uint32_t crc32cUpdate(uint32_t crc, const uint8_t* data, size_t n) {
  static const uint32_t kTable[256] TURMELL_PROTOCOL_FLASH = {
      0x00000000u, 0xF26B8303u, 0xE13B70F7u, 0x1350F3F4u, 0xC79A971Fu, 0x35F1141Cu, 0x26A1E7E8u,
      0xD4CA64EBu, 0x8AD958CFu, 0x78B2DBCCu, 0x6BE22838u, 0x9989AB3Bu, 0x4D43CFD0u, 0xBF284CD3u,
      0xAC78BF27u, 0x5E133C24u, 0x105EC76Fu, 0xE235446Cu, 0xF165B798u, 0x030E349Bu, 0xD7C45070u,
      0x25AFD373u, 0x36FF2087u, 0xC494A384u, 0x9A879FA0u, 0x68EC1CA3u, 0x7BBCEF57u, 0x89D76C54u,
      0x5D1D08BFu, 0xAF768BBCu, 0xBC267848u, 0x4E4DFB4Bu, 0x20BD8EDEu, 0xD2D60DDDu, 0xC186FE29u,
      0x33ED7D2Au, 0xE72719C1u, 0x154C9AC2u, 0x061C6936u, 0xF477EA35u, 0xAA64D611u, 0x580F5512u,
      0x4B5FA6E6u, 0xB93425E5u, 0x6DFE410Eu, 0x9F95C20Du, 0x8CC531F9u, 0x7EAEB2FAu, 0x30E349B1u,
      0xC288CAB2u, 0xD1D83946u, 0x23B3BA45u, 0xF779DEAEu, 0x05125DADu, 0x1642AE59u, 0xE4292D5Au,
      0xBA3A117Eu, 0x4851927Du, 0x5B016189u, 0xA96AE28Au, 0x7DA08661u, 0x8FCB0562u, 0x9C9BF696u,
      0x6EF07595u, 0x417B1DBCu, 0xB3109EBFu, 0xA0406D4Bu, 0x522BEE48u, 0x86E18AA3u, 0x748A09A0u,
      0x67DAFA54u, 0x95B17957u, 0xCBA24573u, 0x39C9C670u, 0x2A993584u, 0xD8F2B687u, 0x0C38D26Cu,
      0xFE53516Fu, 0xED03A29Bu, 0x1F682198u, 0x5125DAD3u, 0xA34E59D0u, 0xB01EAA24u, 0x42752927u,
      0x96BF4DCCu, 0x64D4CECFu, 0x77843D3Bu, 0x85EFBE38u, 0xDBFC821Cu, 0x2997011Fu, 0x3AC7F2EBu,
      0xC8AC71E8u, 0x1C661503u, 0xEE0D9600u, 0xFD5D65F4u, 0x0F36E6F7u, 0x61C69362u, 0x93AD1061u,
      0x80FDE395u, 0x72966096u, 0xA65C047Du, 0x5437877Eu, 0x4767748Au, 0xB50CF789u, 0xEB1FCBADu,
      0x197448AEu, 0x0A24BB5Au, 0xF84F3859u, 0x2C855CB2u, 0xDEEEDFB1u, 0xCDBE2C45u, 0x3FD5AF46u,
      0x7198540Du, 0x83F3D70Eu, 0x90A324FAu, 0x62C8A7F9u, 0xB602C312u, 0x44694011u, 0x5739B3E5u,
      0xA55230E6u, 0xFB410CC2u, 0x092A8FC1u, 0x1A7A7C35u, 0xE811FF36u, 0x3CDB9BDDu, 0xCEB018DEu,
      0xDDE0EB2Au, 0x2F8B6829u, 0x82F63B78u, 0x709DB87Bu, 0x63CD4B8Fu, 0x91A6C88Cu, 0x456CAC67u,
      0xB7072F64u, 0xA457DC90u, 0x563C5F93u, 0x082F63B7u, 0xFA44E0B4u, 0xE9141340u, 0x1B7F9043u,
      0xCFB5F4A8u, 0x3DDE77ABu, 0x2E8E845Fu, 0xDCE5075Cu, 0x92A8FC17u, 0x60C37F14u, 0x73938CE0u,
      0x81F80FE3u, 0x55326B08u, 0xA759E80Bu, 0xB4091BFFu, 0x466298FCu, 0x1871A4D8u, 0xEA1A27DBu,
      0xF94AD42Fu, 0x0B21572Cu, 0xDFEB33C7u, 0x2D80B0C4u, 0x3ED04330u, 0xCCBBC033u, 0xA24BB5A6u,
      0x502036A5u, 0x4370C551u, 0xB11B4652u, 0x65D122B9u, 0x97BAA1BAu, 0x84EA524Eu, 0x7681D14Du,
      0x2892ED69u, 0xDAF96E6Au, 0xC9A99D9Eu, 0x3BC21E9Du, 0xEF087A76u, 0x1D63F975u, 0x0E330A81u,
      0xFC588982u, 0xB21572C9u, 0x407EF1CAu, 0x532E023Eu, 0xA145813Du, 0x758FE5D6u, 0x87E466D5u,
      0x94B49521u, 0x66DF1622u, 0x38CC2A06u, 0xCAA7A905u, 0xD9F75AF1u, 0x2B9CD9F2u, 0xFF56BD19u,
      0x0D3D3E1Au, 0x1E6DCDEEu, 0xEC064EEDu, 0xC38D26C4u, 0x31E6A5C7u, 0x22B65633u, 0xD0DDD530u,
      0x0417B1DBu, 0xF67C32D8u, 0xE52CC12Cu, 0x1747422Fu, 0x49547E0Bu, 0xBB3FFD08u, 0xA86F0EFCu,
      0x5A048DFFu, 0x8ECEE914u, 0x7CA56A17u, 0x6FF599E3u, 0x9D9E1AE0u, 0xD3D3E1ABu, 0x21B862A8u,
      0x32E8915Cu, 0xC083125Fu, 0x144976B4u, 0xE622F5B7u, 0xF5720643u, 0x07198540u, 0x590AB964u,
      0xAB613A67u, 0xB831C993u, 0x4A5A4A90u, 0x9E902E7Bu, 0x6CFBAD78u, 0x7FAB5E8Cu, 0x8DC0DD8Fu,
      0xE330A81Au, 0x115B2B19u, 0x020BD8EDu, 0xF0605BEEu, 0x24AA3F05u, 0xD6C1BC06u, 0xC5914FF2u,
      0x37FACCF1u, 0x69E9F0D5u, 0x9B8273D6u, 0x88D28022u, 0x7AB90321u, 0xAE7367CAu, 0x5C18E4C9u,
      0x4F48173Du, 0xBD23943Eu, 0xF36E6F75u, 0x0105EC76u, 0x12551F82u, 0xE03E9C81u, 0x34F4F86Au,
      0xC69F7B69u, 0xD5CF889Du, 0x27A40B9Eu, 0x79B737BAu, 0x8BDCB4B9u, 0x988C474Du, 0x6AE7C44Eu,
      0xBE2DA0A5u, 0x4C4623A6u, 0x5F16D052u, 0xAD7D5351u,
  };
  for (size_t i = 0; i < n; ++i) {
    crc = (crc >> 8) ^ turmellCrcTableRead(&kTable[(crc ^ data[i]) & 0xFFu]);
  }
  return crc;
}

inline uint32_t crc32c(const uint8_t* data, size_t n) {
  return crc32cUpdate(0xFFFFFFFFu, data, n) ^ 0xFFFFFFFFu;
}

// ---------------------------------------------------------------------------------------------
// COBS (Cheshire & Baker 1999)

// Encodes n bytes into out (room for n + n / 254 + 1 bytes), without the delimiter. Returns the
// encoded length: n + 1 for n ≤ 254. A run of 254 non-zero bytes at the end gets no extra code
// byte (as in the reference examples).
inline size_t cobsEncode(const uint8_t* in, size_t n, uint8_t* out) {
  size_t codeAt = 0;
  size_t o = 1;
  uint8_t code = 1;
  for (size_t i = 0; i < n; ++i) {
    if (in[i] == 0) {
      out[codeAt] = code;
      codeAt = o++;
      code = 1;
    } else {
      out[o++] = in[i];
      if (++code == 0xFF && i + 1 < n) {
        out[codeAt] = code;
        codeAt = o++;
        code = 1;
      }
    }
  }
  out[codeAt] = code;
  return o;
}

// Decodes n encoded bytes (no delimiter) into out; in and out may be the same buffer. Returns
// false when the input is not valid COBS (a zero byte, or a code running past the end).
inline bool cobsDecode(const uint8_t* in, size_t n, uint8_t* out, size_t* outLength) {
  size_t i = 0;
  size_t o = 0;
  while (i < n) {
    const uint8_t code = in[i++];
    if (code == 0) return false;
    if (i + code - 1 > n) return false;
    for (uint8_t k = 1; k < code; ++k) {
      const uint8_t b = in[i++];
      if (b == 0) return false;
      out[o++] = b;
    }
    if (code != 0xFF && i < n) out[o++] = 0;
  }
  *outLength = o;
  return true;
}

// ---------------------------------------------------------------------------------------------
// Little-endian field writer and reader over caller-owned buffers

struct ByteWriter {
  uint8_t* data;
  size_t capacity;
  size_t size;
  bool overflow;

  void u8(uint8_t v) {
    if (size >= capacity) {
      overflow = true;
      return;
    }
    data[size++] = v;
  }
  void u16(uint16_t v) {
    u8(static_cast<uint8_t>(v & 0xFFu));
    u8(static_cast<uint8_t>(v >> 8));
  }
  void u32(uint32_t v) {
    u16(static_cast<uint16_t>(v & 0xFFFFu));
    u16(static_cast<uint16_t>(v >> 16));
  }
  void i16(int16_t v) { u16(static_cast<uint16_t>(v)); }
  void f32(float v) {
    uint32_t bits;
    memcpy(&bits, &v, 4);
    u32(bits);
  }
  void bytes(const uint8_t* p, size_t n) {
    for (size_t i = 0; i < n; ++i) u8(p[i]);
  }
};

inline ByteWriter makeWriter(uint8_t* data, size_t capacity) {
  ByteWriter w = {data, capacity, 0, false};
  return w;
}

struct ByteReader {
  const uint8_t* data;
  size_t size;
  size_t position;
  bool underflow;

  uint8_t u8() {
    if (position >= size) {
      underflow = true;
      return 0;
    }
    return data[position++];
  }
  uint16_t u16() {
    const uint16_t lo = u8();
    const uint16_t hi = u8();
    return static_cast<uint16_t>(lo | (hi << 8));
  }
  uint32_t u32() {
    const uint32_t lo = u16();
    const uint32_t hi = u16();
    return lo | (hi << 16);
  }
  int16_t i16() { return static_cast<int16_t>(u16()); }
  float f32() {
    const uint32_t bits = u32();
    float v;
    memcpy(&v, &bits, 4);
    return v;
  }
  void bytes(uint8_t* p, size_t n) {
    for (size_t i = 0; i < n; ++i) p[i] = u8();
  }
  // True when every byte was read and none was missing.
  bool exhausted() const { return !underflow && position == size; }
};

inline ByteReader makeReader(const uint8_t* data, size_t size) {
  ByteReader r = {data, size, 0, false};
  return r;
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
