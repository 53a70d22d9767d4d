#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

#include "turmell/protocol/WireProtocol.h"

// The pure frame decoder of the device stream: bytes in, frames out, no I/O. The same input
// gives the same frames and counters whatever its chunking.
namespace turmell::protocol {

using FrameBody = std::variant<std::monostate, SamplePayload, StatusPayload, IdentifyPayload,
                               ReplyPayload, CalibrationPayload>;

struct DecodedFrame {
  FrameStatus status = FrameStatus::Incomplete;
  std::uint64_t streamOffset = 0;  // index of the frame's first byte in everything fed so far
  std::size_t wireBytes = 0;       // bytes it took on the wire, delimiter included

  // Meaningful when status == Ok.
  FrameHeader header{};
  FrameBody body;
  // Frames missing between this frame and the previous Ok frame (sequence gap). At a new boot:
  // the frames of the new boot before this one (its sequence number); 0 for the first frame the
  // decoder ever sees, since it may have joined a running stream.
  std::uint32_t missingBefore = 0;
  bool newBoot = false;  // first Ok frame, or boot id differs from the previous Ok frame's
  // Samples only: deviceTime_us unwrapped across its 2^32 µs wrap within one boot.
  std::uint64_t deviceTime_us = 0;

  bool ok() const { return status == FrameStatus::Ok; }
  const SamplePayload* sample() const { return std::get_if<SamplePayload>(&body); }
  const StatusPayload* deviceStatus() const { return std::get_if<StatusPayload>(&body); }
  const IdentifyPayload* identify() const { return std::get_if<IdentifyPayload>(&body); }
  const ReplyPayload* reply() const { return std::get_if<ReplyPayload>(&body); }
  const CalibrationPayload* calibration() const { return std::get_if<CalibrationPayload>(&body); }
};

// Every byte fed is, at any time, in exactly one of: an Ok frame (bytesInFrames), skipped
// (bytesSkipped: bad, malformed, incomplete frames and idle delimiters) or pending (the frame
// still open, Decoder::pendingBytes()).
struct DecoderCounters {
  std::uint64_t bytesTotal = 0;
  std::uint64_t bytesInFrames = 0;
  std::uint64_t bytesSkipped = 0;
  std::uint64_t framesOk = 0;
  std::uint64_t framesBadCrc = 0;
  std::uint64_t framesMalformed = 0;   // bad COBS, too short or long, unknown type, bad length
  std::uint64_t framesIncomplete = 0;  // cut off by finish()
  std::uint64_t samples = 0;
  std::uint64_t statusFrames = 0;
  std::uint64_t identifyFrames = 0;
  std::uint64_t replies = 0;
  std::uint64_t calibrationFrames = 0;
  std::uint64_t seqGaps = 0;        // discontinuities of the sequence number
  std::uint64_t framesMissing = 0;  // sum of their sizes (DecodedFrame::missingBefore)
  std::uint64_t reboots = 0;        // boot id changes after the first Ok frame

  std::uint64_t framesBad() const { return framesBadCrc + framesMalformed + framesIncomplete; }
  bool operator==(const DecoderCounters&) const = default;
};

class Decoder {
 public:
  // Decodes `bytes`, appending every frame that ends in them (Ok, BadCrc or Malformed) to `out`.
  void feed(std::span<const std::uint8_t> bytes, std::vector<DecodedFrame>& out);
  std::vector<DecodedFrame> feed(std::span<const std::uint8_t> bytes);

  // Ends the input (end of file, port closed): a frame still open is appended as Incomplete.
  // Decoding may go on afterwards; the sequence bookkeeping is kept.
  void finish(std::vector<DecodedFrame>& out);

  const DecoderCounters& counters() const { return m_counters; }
  std::size_t pendingBytes() const { return m_accumulator.pendingBytes(); }

 private:
  void onFrameDone(std::vector<DecodedFrame>& out);
  void track(DecodedFrame& f);

  FrameAccumulator<kMaxEncodedBytes> m_accumulator;
  DecoderCounters m_counters;
  std::uint64_t m_offset = 0;  // bytes fed so far
  bool m_haveLast = false;
  std::uint16_t m_lastBootId = 0;
  std::uint16_t m_lastSequence = 0;
  bool m_haveTime = false;
  std::uint32_t m_lastTime_us = 0;
  std::uint64_t m_timeWraps = 0;
};

// Decodes a whole recorded stream (feed + finish).
std::vector<DecodedFrame> decodeAll(std::span<const std::uint8_t> bytes,
                                    DecoderCounters* counters = nullptr);

// Unit conversions of the raw sample fields.
inline double ewmaCounts(std::uint16_t ewma_q6) { return ewma_q6 / 64.0; }
inline double accel_g(std::int16_t counts) { return counts / double(kAccelCountsPerG); }
inline double gyro_dps(std::int16_t counts) { return counts * 10.0 / kGyroCountsPerDps_x10; }

}  // namespace turmell::protocol
