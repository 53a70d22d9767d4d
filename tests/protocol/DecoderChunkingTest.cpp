#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "StreamBuilder.h"
#include "turmell/protocol/Decoder.h"

using namespace turmell::protocol;
using namespace turmell::protocol::test;

namespace {

// A stream with everything the decoder must survive: joined mid-frame, all frame types, a
// sequence wrap, a reboot, bit errors, dropped bytes, garbage, idle delimiters and a truncated
// tail.
Bytes messyStream() {
  std::mt19937 rng(2024);
  Bytes s;
  const Bytes first = sampleFrame(3, 65400);
  s.insert(s.end(), first.begin() + 17, first.end());
  std::uint16_t seq = 65401;
  std::uint32_t t = 0xFFF00000u;
  std::uint16_t boot = 3;
  for (int i = 0; i < 260; ++i) {
    Bytes f;
    if (i % 50 == 49) {
      f = encodeFrame(boot, seq, makeStatus(i));
    } else if (i == 120) {
      f = encodeFrame(boot, seq,
                      IdentifyPayload{0, kProtocolVersion, {0, 1, 0}, 77, 7, 2, 10, kMaxRate_hz});
    } else {
      f = encodeFrame(boot, seq, makeSample(t, rng()));
    }
    switch (rng() % 12) {
      case 0:
        f[rng() % (f.size() - 1)] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
        break;
      case 1:
        f.erase(f.begin() + static_cast<long>(rng() % f.size()));
        break;
      case 2:
        for (int k = 0; k < 9; ++k) s.push_back(static_cast<std::uint8_t>(rng()));
        break;
      case 3:
        s.push_back(0);
        break;
      default:
        break;
    }
    append(s, f);
    ++seq;
    t += 5000;
    if (i == 180) {
      boot = 4;
      seq = 0;
      t = 10;
    }
  }
  const Bytes last = sampleFrame(boot, seq);
  s.insert(s.end(), last.begin(), last.begin() + 31);
  return s;
}

// The decoding of the frames, cheap to compare: with the same input bytes, frames at the same
// offsets with the same status and bookkeeping have the same bodies (parsing is a function of
// the bytes). A few chunk sizes also compare the bodies in full.
struct Key {
  FrameStatus status;
  std::uint64_t offset;
  std::size_t wireBytes;
  std::uint16_t bootId, sequence;
  std::uint32_t missing;
  bool newBoot;
  std::uint64_t time_us;
  bool operator==(const Key&) const = default;
};

std::vector<Key> keys(const std::vector<DecodedFrame>& frames) {
  std::vector<Key> k;
  for (const auto& f : frames) {
    k.push_back({f.status, f.streamOffset, f.wireBytes, f.header.bootId, f.header.sequence,
                 f.missingBefore, f.newBoot, f.deviceTime_us});
  }
  return k;
}

}  // namespace

TEST(DecoderChunking, GivesTheSameFramesForEveryChunkSizeFrom1To4096) {
  const Bytes stream = messyStream();
  DecoderCounters reference;
  const auto referenceFrames = decodeAll(stream, &reference);
  const auto expected = describe(referenceFrames);
  const auto expectedKeys = keys(referenceFrames);
  ASSERT_GT(reference.framesOk, 150u);
  ASSERT_GT(reference.framesBad(), 20u);
  ASSERT_EQ(reference.reboots, 1u);
  ASSERT_EQ(reference.framesIncomplete, 1u);
  ASSERT_EQ(reference.bytesTotal, reference.bytesInFrames + reference.bytesSkipped);

  for (std::size_t chunk = 1; chunk <= 4096; ++chunk) {
    Decoder d;
    std::vector<DecodedFrame> frames;
    for (std::size_t at = 0; at < stream.size(); at += chunk) {
      const std::size_t n = std::min(chunk, stream.size() - at);
      d.feed(std::span(stream).subspan(at, n), frames);
    }
    d.finish(frames);
    ASSERT_EQ(d.counters(), reference) << "chunk " << chunk;
    ASSERT_EQ(keys(frames), expectedKeys) << "chunk " << chunk;
    if (chunk == 1 || chunk == 61 || chunk == 4096) {
      ASSERT_EQ(describe(frames), expected) << "chunk " << chunk;
    }
  }
}

TEST(DecoderChunking, GivesTheSameFramesForRandomSplits) {
  const Bytes stream = messyStream();
  DecoderCounters reference;
  const auto expected = describe(decodeAll(stream, &reference));
  std::mt19937 rng(99);
  for (int trial = 0; trial < 200; ++trial) {
    Decoder d;
    std::vector<DecodedFrame> frames;
    std::size_t at = 0;
    while (at < stream.size()) {
      const std::size_t n = std::min<std::size_t>(rng() % 300, stream.size() - at);
      d.feed(std::span(stream).subspan(at, n), frames);  // empty chunks included
      at += n;
    }
    d.finish(frames);
    ASSERT_EQ(d.counters(), reference);
    ASSERT_EQ(describe(frames), expected);
  }
}

TEST(DecoderChunking, SplitsAFrameAtEveryPosition) {
  Bytes stream = sampleFrame(1, 0);
  append(stream, sampleFrame(1, 1));
  const auto expected = describe(decodeAll(stream));
  for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
    Decoder d;
    std::vector<DecodedFrame> frames;
    d.feed(std::span(stream).first(cut), frames);
    d.feed(std::span(stream).subspan(cut), frames);
    d.finish(frames);
    EXPECT_EQ(describe(frames), expected) << cut;
  }
}
