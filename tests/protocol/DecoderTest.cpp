#include <gtest/gtest.h>

#include <vector>

#include "StreamBuilder.h"
#include "turmell/protocol/Decoder.h"

using namespace turmell::protocol;
using namespace turmell::protocol::test;

namespace {

void expectBytesAccountedFor(const Decoder& d) {
  const DecoderCounters& c = d.counters();
  EXPECT_EQ(c.bytesTotal, c.bytesInFrames + c.bytesSkipped + d.pendingBytes());
}

std::vector<DecodedFrame> okFrames(const std::vector<DecodedFrame>& frames) {
  std::vector<DecodedFrame> ok;
  for (const auto& f : frames) {
    if (f.ok()) ok.push_back(f);
  }
  return ok;
}

}  // namespace

TEST(Decoder, DecodesConsecutiveFramesWithoutGaps) {
  Bytes stream;
  for (std::uint16_t seq = 0; seq < 100; ++seq) append(stream, sampleFrame(7, seq, seq * 5000u));
  DecoderCounters c;
  const auto frames = decodeAll(stream, &c);
  ASSERT_EQ(frames.size(), 100u);
  for (std::uint16_t i = 0; i < 100; ++i) {
    EXPECT_TRUE(frames[i].ok());
    EXPECT_EQ(frames[i].header.sequence, i);
    EXPECT_EQ(frames[i].missingBefore, 0u);
  }
  EXPECT_TRUE(frames[0].newBoot);
  EXPECT_EQ(c.framesOk, 100u);
  EXPECT_EQ(c.samples, 100u);
  EXPECT_EQ(c.bytesSkipped, 0u);
  EXPECT_EQ(c.seqGaps, 0u);
  EXPECT_EQ(c.bytesInFrames, stream.size());
}

TEST(Decoder, SkipsGarbageBeforeTheFirstDelimiterAndCountsItExactly) {
  // Joining a running stream: the tail of a frame, then whole frames.
  const Bytes whole = sampleFrame(1, 10);
  Bytes stream(whole.begin() + 20, whole.end());
  const std::size_t garbage = stream.size();
  append(stream, sampleFrame(1, 11));
  Decoder d;
  const auto frames = d.feed(stream);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_NE(frames[0].status, FrameStatus::Ok);
  EXPECT_TRUE(frames[1].ok());
  EXPECT_EQ(d.counters().bytesSkipped, garbage);
  expectBytesAccountedFor(d);
}

TEST(Decoder, ReportsBadCrcAndResynchronisesOnTheNextFrame) {
  Bytes stream = sampleFrame(1, 0);
  Bytes bad = sampleFrame(1, 1);
  bad[30] ^= 0x10;  // a payload byte, still non-zero after the flip
  ASSERT_NE(bad[30], 0);
  append(stream, bad);
  append(stream, sampleFrame(1, 2));
  Decoder d;
  const auto frames = d.feed(stream);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_TRUE(frames[0].ok());
  EXPECT_EQ(frames[1].status, FrameStatus::BadCrc);
  EXPECT_EQ(frames[1].wireBytes, bad.size());
  EXPECT_TRUE(frames[2].ok());
  EXPECT_EQ(frames[2].missingBefore, 1u);
  EXPECT_EQ(d.counters().framesBadCrc, 1u);
  EXPECT_EQ(d.counters().bytesSkipped, bad.size());
  EXPECT_EQ(d.counters().seqGaps, 1u);
  EXPECT_EQ(d.counters().framesMissing, 1u);
}

TEST(Decoder, NeverAcceptsASingleBitErrorAndAlwaysRecovers) {
  const Bytes original = sampleFrame(2, 5, 99);
  const Bytes next = sampleFrame(2, 6, 100);
  for (std::size_t byte = 0; byte + 1 < original.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      Bytes stream = original;
      stream[byte] ^= static_cast<std::uint8_t>(1u << bit);
      append(stream, next);
      Decoder d;
      std::vector<DecodedFrame> frames = d.feed(stream);
      d.finish(frames);
      ASSERT_FALSE(frames.empty());
      for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
        EXPECT_FALSE(frames[i].ok()) << byte << ":" << bit;
      }
      EXPECT_TRUE(frames.back().ok()) << byte << ":" << bit;
      EXPECT_EQ(frames.back().header.sequence, 6);
      expectBytesAccountedFor(d);
    }
  }
}

TEST(Decoder, ReportsATruncatedFrameAsIncompleteAtTheEnd) {
  Bytes stream = sampleFrame(1, 0);
  const Bytes cut = sampleFrame(1, 1);
  stream.insert(stream.end(), cut.begin(), cut.begin() + 25);
  Decoder d;
  std::vector<DecodedFrame> frames = d.feed(stream);
  EXPECT_EQ(frames.size(), 1u);
  EXPECT_EQ(d.pendingBytes(), 25u);
  expectBytesAccountedFor(d);
  d.finish(frames);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].status, FrameStatus::Incomplete);
  EXPECT_EQ(frames[1].wireBytes, 25u);
  EXPECT_EQ(frames[1].streamOffset, cut.size());
  EXPECT_EQ(d.counters().framesIncomplete, 1u);
  EXPECT_EQ(d.counters().bytesSkipped, 25u);
  EXPECT_EQ(d.pendingBytes(), 0u);
  expectBytesAccountedFor(d);
}

TEST(Decoder, ATruncationInsideTheStreamCostsTwoFramesAtMost) {
  Bytes stream = sampleFrame(1, 0);
  const Bytes cut = sampleFrame(1, 1);
  stream.insert(stream.end(), cut.begin(), cut.begin() + 30);  // tail and delimiter lost
  append(stream, sampleFrame(1, 2));
  append(stream, sampleFrame(1, 3));
  DecoderCounters c;
  const auto ok = okFrames(decodeAll(stream, &c));
  ASSERT_EQ(ok.size(), 2u);
  EXPECT_EQ(ok[1].header.sequence, 3);
  EXPECT_EQ(ok[1].missingBefore, 2u);
  EXPECT_EQ(c.framesMissing, 2u);
  EXPECT_EQ(c.framesOk + c.framesBad(), 3u);
}

TEST(Decoder, CountsGapsAcrossTheSequenceWrap) {
  Bytes stream;
  append(stream, sampleFrame(4, 65533));
  append(stream, sampleFrame(4, 65534));
  append(stream, sampleFrame(4, 65535));
  append(stream, sampleFrame(4, 0));  // wrap, no gap
  append(stream, sampleFrame(4, 3));  // 1 and 2 missing
  append(stream, sampleFrame(4, 1));  // 3 + 65534 mod 2^16: 65533 missing
  DecoderCounters c;
  const auto frames = decodeAll(stream, &c);
  ASSERT_EQ(frames.size(), 6u);
  EXPECT_EQ(frames[3].missingBefore, 0u);
  EXPECT_EQ(frames[4].missingBefore, 2u);
  EXPECT_EQ(frames[5].missingBefore, 65533u);  // 4 .. 65536
  EXPECT_EQ(c.seqGaps, 2u);
  EXPECT_EQ(c.framesMissing, 65535u);
}

TEST(Decoder, AGapSpanningTheWrapIsCountedOnce) {
  Bytes stream;
  append(stream, sampleFrame(4, 65530));
  append(stream, sampleFrame(4, 4));  // 65531..65535 and 0..3 missing: 9 frames
  DecoderCounters c;
  const auto frames = decodeAll(stream, &c);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].missingBefore, 9u);
  EXPECT_EQ(c.seqGaps, 1u);
}

TEST(Decoder, StartsANewSequenceAtReboot) {
  Bytes stream;
  append(stream, sampleFrame(10, 500));  // joined a running device: no gap
  append(stream, sampleFrame(10, 501));
  append(stream, sampleFrame(11, 0));  // reset: new boot id, from 0
  append(stream, sampleFrame(11, 1));
  append(stream, sampleFrame(12, 3));  // another reset; frames 0..2 of boot 12 lost
  DecoderCounters c;
  const auto frames = decodeAll(stream, &c);
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_TRUE(frames[0].newBoot);
  EXPECT_EQ(frames[0].missingBefore, 0u);
  EXPECT_FALSE(frames[1].newBoot);
  EXPECT_TRUE(frames[2].newBoot);
  EXPECT_EQ(frames[2].missingBefore, 0u);
  EXPECT_TRUE(frames[4].newBoot);
  EXPECT_EQ(frames[4].missingBefore, 3u);
  EXPECT_EQ(c.reboots, 2u);
  EXPECT_EQ(c.seqGaps, 1u);
  EXPECT_EQ(c.framesMissing, 3u);
}

TEST(Decoder, SequenceCountsEveryFrameTypeTogether) {
  Bytes stream;
  append(stream, sampleFrame(1, 0));
  append(stream, encodeFrame(1, 1, makeStatus(10)));
  append(stream, encodeFrame(1, 2, ReplyPayload{1, Command::StartStreaming, CommandResult::Ok}));
  append(stream, sampleFrame(1, 3));
  DecoderCounters c;
  decodeAll(stream, &c);
  EXPECT_EQ(c.seqGaps, 0u);
  EXPECT_EQ(c.samples, 2u);
  EXPECT_EQ(c.statusFrames, 1u);
  EXPECT_EQ(c.replies, 1u);
}

TEST(Decoder, UnwrapsTheDeviceClockWithinABoot) {
  Bytes stream;
  append(stream, sampleFrame(1, 0, 0xFFFFF000u));
  append(stream, sampleFrame(1, 1, 0x00000100u));
  append(stream, sampleFrame(2, 0, 0x00000050u));  // reboot: clock restarts
  const auto frames = decodeAll(stream);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].deviceTime_us, 0xFFFFF000u);
  EXPECT_EQ(frames[1].deviceTime_us, 0x100000100ull);
  EXPECT_EQ(frames[2].deviceTime_us, 0x50u);
}

TEST(Decoder, ReportsValidCrcWithUnknownTypeOrWrongLengthAsMalformed) {
  std::uint8_t buf[kMaxPayloadBytes + kCrcBytes] = {0x7E, 1, 0, 2, 0, 9, 9};
  Bytes stream = sealPayload(buf, 7);  // unknown type
  SamplePayload s = makeSample(0, 1);
  const std::size_t n = writeSample(buf, 1, 3, s);
  append(stream, sealPayload(buf, n - 1));  // a sample one byte short
  append(stream, sampleFrame(1, 4));
  DecoderCounters c;
  const auto frames = decodeAll(stream, &c);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].status, FrameStatus::Malformed);
  EXPECT_EQ(frames[1].status, FrameStatus::Malformed);
  EXPECT_TRUE(frames[2].ok());
  EXPECT_EQ(c.framesMalformed, 2u);
}

TEST(Decoder, DiscardsOverlongRunsUntilTheNextDelimiter) {
  Bytes stream(1000, 0x41);
  stream.push_back(0);
  append(stream, sampleFrame(1, 0));
  Decoder d;
  const auto frames = d.feed(stream);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].status, FrameStatus::Malformed);
  EXPECT_EQ(frames[0].wireBytes, 1001u);
  EXPECT_TRUE(frames[1].ok());
  EXPECT_EQ(d.counters().bytesSkipped, 1001u);
  expectBytesAccountedFor(d);
}

TEST(Decoder, TreatsRepeatedDelimitersAsIdleFiller) {
  Bytes stream = {0, 0, 0};
  append(stream, sampleFrame(1, 0));
  stream.push_back(0);
  Decoder d;
  const auto frames = d.feed(stream);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].ok());
  EXPECT_EQ(frames[0].streamOffset, 3u);
  EXPECT_EQ(d.counters().bytesSkipped, 4u);
  EXPECT_EQ(d.counters().framesBad(), 0u);
}

TEST(Decoder, ReportsShortFramesAsMalformed) {
  const Bytes stream = {0x02, 0x55, 0x00, 0x01, 0x01, 0x00};
  DecoderCounters c;
  const auto frames = decodeAll(stream, &c);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].status, FrameStatus::Malformed);
  EXPECT_EQ(frames[1].status, FrameStatus::Malformed);
  EXPECT_EQ(c.bytesSkipped, stream.size());
}

TEST(Decoder, ConvertsRawFieldsToUnits) {
  EXPECT_DOUBLE_EQ(ewmaCounts(64 * 512 + 32), 512.5);
  EXPECT_DOUBLE_EQ(accel_g(-16384), -1.0);
  EXPECT_DOUBLE_EQ(gyro_dps(131 * 2), 2.0);
}
