#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string_view>
#include <vector>

#include "CrcDistance.h"
#include "turmell/protocol/WireProtocol.h"

using namespace turmell::protocol;

namespace {

std::uint32_t crcOf(const std::vector<std::uint8_t>& v) { return crc32c(v.data(), v.size()); }

// Bit-at-a-time CRC-32C, the textbook definition, to check the table against.
std::uint32_t bitwiseCrc32c(const std::uint8_t* p, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ ((c & 1u) ? 0x82F63B78u : 0u);
  }
  return ~c;
}

}  // namespace

TEST(Crc32c, MatchesTheStandardCheckValue) {
  constexpr std::string_view kCheck = "123456789";
  EXPECT_EQ(crc32c(reinterpret_cast<const std::uint8_t*>(kCheck.data()), kCheck.size()),
            0xE3069283u);
}

// RFC 3720 (iSCSI), appendix B.4.
TEST(Crc32c, MatchesTheIscsiTestVectors) {
  std::vector<std::uint8_t> zeros(32, 0x00), ones(32, 0xFF), up(32), down(32);
  for (int i = 0; i < 32; ++i) {
    up[i] = static_cast<std::uint8_t>(i);
    down[i] = static_cast<std::uint8_t>(31 - i);
  }
  EXPECT_EQ(crcOf(zeros), 0x8A9136AAu);
  EXPECT_EQ(crcOf(ones), 0x62A8AB43u);
  EXPECT_EQ(crcOf(up), 0x46DD794Eu);
  EXPECT_EQ(crcOf(down), 0x113FDB5Cu);
}

TEST(Crc32c, ByteTableAgreesWithBitwiseDefinition) {
  std::vector<std::uint8_t> data(300);
  std::uint32_t x = 12345;
  for (auto& b : data) {
    x = x * 1103515245u + 12345u;
    b = static_cast<std::uint8_t>(x >> 16);
  }
  for (std::size_t n = 0; n <= data.size(); n += 7) {
    EXPECT_EQ(crc32c(data.data(), n), bitwiseCrc32c(data.data(), n)) << n;
  }
}

TEST(Crc32c, UpdatesIncrementally) {
  const std::uint8_t data[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const std::uint32_t whole = crc32c(data, sizeof data);
  const std::uint32_t part = crc32cUpdate(crc32cUpdate(0xFFFFFFFFu, data, 4), data + 4, 6);
  EXPECT_EQ(part ^ 0xFFFFFFFFu, whole);
}

// The error-detection strength claimed in docs/protocol.md: over the largest frame (payload and
// CRC), every error pattern of up to 4 flipped bits changes the CRC (Hamming distance ≥ 5).
// An error e is undetected iff the XOR of the syndromes of its bits is 0; the syndrome of a
// payload bit is the CRC's linear part of that unit vector, of a CRC bit the bit itself.
TEST(Crc32c, DetectsEveryErrorOfUpToFourBitsInTheLargestFrame) {
  const std::size_t payloadBytes = kCalibrationPayloadBytes;
  std::vector<std::uint32_t> syndrome;
  std::vector<std::uint8_t> unit(payloadBytes, 0);
  for (std::size_t i = 0; i < payloadBytes * 8; ++i) {
    unit[i / 8] = static_cast<std::uint8_t>(1u << (i % 8));
    syndrome.push_back(crc32cUpdate(0, unit.data(), unit.size()));
    unit[i / 8] = 0;
  }
  for (int k = 0; k < 32; ++k) syndrome.push_back(1u << k);
  const std::size_t n = syndrome.size();
  ASSERT_EQ(n, (payloadBytes + kCrcBytes) * 8);

  // Weight 1 and 2: all syndromes non-zero and distinct.
  std::vector<std::uint32_t> singles = syndrome;
  std::sort(singles.begin(), singles.end());
  EXPECT_NE(singles.front(), 0u);
  EXPECT_EQ(std::adjacent_find(singles.begin(), singles.end()), singles.end());

  // Weight 3 and 4: no pair XOR equals a single syndrome or another pair's XOR.
  std::vector<std::uint32_t> pairs;
  pairs.reserve(n * (n - 1) / 2);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) pairs.push_back(syndrome[i] ^ syndrome[j]);
  }
  std::sort(pairs.begin(), pairs.end());
  EXPECT_EQ(std::adjacent_find(pairs.begin(), pairs.end()), pairs.end()) << "weight-4 miss";
  std::size_t weight3 = 0;
  for (const std::uint32_t s : singles) {
    weight3 += std::binary_search(pairs.begin(), pairs.end(), s) ? 1 : 0;
  }
  EXPECT_EQ(weight3, 0u);
}

TEST(Crc32c, DetectsEveryErrorOfUpToFiveBitsInASampleFrame) {
  const auto m = turmell::protocol::test::undetectedErrors(kSamplePayloadBytes, true);
  EXPECT_EQ(m.codewordBits, (kSamplePayloadBytes + kCrcBytes) * 8);
  EXPECT_EQ(m.weight4, 0u);
  EXPECT_EQ(m.weight3or5, 0u);
}
