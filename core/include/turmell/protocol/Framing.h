#pragma once

// The byte-level framing under the Turmell-Meter wire protocol (WireProtocol.h): CRC-32C, COBS
// and the little-endian field writer and reader. Shared by the firmware (avr-gcc 5.4, C++14, no
// standard library) and the host, like WireProtocol.h: plain C++14, no STL, no allocation.

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#if defined(__AVR__)
#include <avr/pgmspace.h>
#endif

namespace turmell {
namespace protocol {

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

}  // namespace protocol
}  // namespace turmell
