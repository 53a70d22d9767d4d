#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "turmell/protocol/WireProtocol.h"

using namespace turmell::protocol;
using Bytes = std::vector<std::uint8_t>;

namespace {

Bytes encode(const Bytes& in) {
  Bytes out(in.size() + in.size() / 254 + 1);
  out.resize(cobsEncode(in.data(), in.size(), out.data()));
  return out;
}

bool decode(const Bytes& in, Bytes* out) {
  out->assign(in.size(), 0);
  std::size_t n = 0;
  if (!cobsDecode(in.data(), in.size(), out->data(), &n)) return false;
  out->resize(n);
  return true;
}

Bytes range(int from, int to) {
  Bytes b;
  for (int i = from; i <= to; ++i) b.push_back(static_cast<std::uint8_t>(i));
  return b;
}

Bytes cat(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

// The examples of Cheshire & Baker's COBS as commonly tabulated.
TEST(Cobs, EncodesTheReferenceExamples) {
  EXPECT_EQ(encode({0x00}), (Bytes{0x01, 0x01}));
  EXPECT_EQ(encode({0x00, 0x00}), (Bytes{0x01, 0x01, 0x01}));
  EXPECT_EQ(encode({0x00, 0x11, 0x00}), (Bytes{0x01, 0x02, 0x11, 0x01}));
  EXPECT_EQ(encode({0x11, 0x22, 0x00, 0x33}), (Bytes{0x03, 0x11, 0x22, 0x02, 0x33}));
  EXPECT_EQ(encode({0x11, 0x22, 0x33, 0x44}), (Bytes{0x05, 0x11, 0x22, 0x33, 0x44}));
  EXPECT_EQ(encode({0x11, 0x00, 0x00, 0x00}), (Bytes{0x02, 0x11, 0x01, 0x01, 0x01}));
  EXPECT_EQ(encode(range(1, 254)), cat({0xFF}, range(1, 254)));
  EXPECT_EQ(encode(range(0, 254)), cat(cat({0x01, 0xFF}, range(1, 254)), {}));
  EXPECT_EQ(encode(range(1, 255)), cat(cat({0xFF}, range(1, 254)), {0x02, 0xFF}));
}

TEST(Cobs, RoundTripsRandomDataWithoutZeroBytes) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    Bytes in(rng() % 600);
    for (auto& b : in) b = (rng() % 4 == 0) ? 0 : static_cast<std::uint8_t>(rng());
    const Bytes enc = encode(in);
    for (const auto b : enc) ASSERT_NE(b, 0);
    Bytes dec;
    ASSERT_TRUE(decode(enc, &dec));
    EXPECT_EQ(dec, in);
  }
}

TEST(Cobs, AddsOneByteUpTo254Bytes) {
  for (std::size_t n = 1; n <= 254; ++n) EXPECT_EQ(encode(Bytes(n, 0x55)).size(), n + 1);
}

TEST(Cobs, RejectsCodesRunningPastTheEnd) {
  Bytes out;
  EXPECT_FALSE(decode({0x05, 0x11, 0x22}, &out));
  EXPECT_FALSE(decode({0x02, 0x00}, &out));
  EXPECT_FALSE(decode({0x00}, &out));
}

TEST(Cobs, DecodesInPlace) {
  const Bytes in = {0x11, 0x00, 0x22, 0x33, 0x00, 0x00, 0x44};
  Bytes buf = encode(in);
  std::size_t n = 0;
  ASSERT_TRUE(cobsDecode(buf.data(), buf.size(), buf.data(), &n));
  buf.resize(n);
  EXPECT_EQ(buf, in);
}
