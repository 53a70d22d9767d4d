#include "turmell/protocol/Decoder.h"

namespace turmell::protocol {

namespace {

// Parses an Ok payload into its typed body; false when the type is unknown or the length wrong.
bool parseBody(const std::uint8_t* p, std::size_t n, FrameHeader* header, FrameBody* body) {
  if (!parseHeader(p, n, header)) return false;
  switch (header->type) {
    case FrameType::Sample: {
      SamplePayload s;
      if (!parseSample(p, n, &s)) return false;
      *body = s;
      return true;
    }
    case FrameType::Status: {
      StatusPayload s;
      if (!parseStatus(p, n, &s)) return false;
      *body = s;
      return true;
    }
    case FrameType::Identify: {
      IdentifyPayload s;
      if (!parseIdentify(p, n, &s)) return false;
      *body = s;
      return true;
    }
    case FrameType::Reply: {
      ReplyPayload s;
      if (!parseReply(p, n, &s)) return false;
      *body = s;
      return true;
    }
    case FrameType::Calibration: {
      CalibrationPayload s;
      if (!parseCalibration(p, n, &s)) return false;
      *body = s;
      return true;
    }
  }
  return false;
}

}  // namespace

void Decoder::feed(std::span<const std::uint8_t> bytes, std::vector<DecodedFrame>& out) {
  for (const std::uint8_t b : bytes) {
    const PushEvent e = m_accumulator.push(b);
    ++m_offset;
    ++m_counters.bytesTotal;
    if (e == PushEvent::Idle) {
      ++m_counters.bytesSkipped;
    } else if (e == PushEvent::FrameDone) {
      onFrameDone(out);
    }
  }
}

std::vector<DecodedFrame> Decoder::feed(std::span<const std::uint8_t> bytes) {
  std::vector<DecodedFrame> out;
  feed(bytes, out);
  return out;
}

void Decoder::finish(std::vector<DecodedFrame>& out) {
  const std::size_t pending = m_accumulator.pendingBytes();
  if (pending == 0) return;
  DecodedFrame f;
  f.status = FrameStatus::Incomplete;
  f.wireBytes = pending;
  f.streamOffset = m_offset - pending;
  m_accumulator.reset();
  ++m_counters.framesIncomplete;
  m_counters.bytesSkipped += pending;
  out.push_back(std::move(f));
}

void Decoder::onFrameDone(std::vector<DecodedFrame>& out) {
  DecodedFrame f;
  f.wireBytes = m_accumulator.wireSize();
  f.streamOffset = m_offset - f.wireBytes;
  f.status = m_accumulator.status();
  if (f.status == FrameStatus::Ok &&
      !parseBody(m_accumulator.payload(), m_accumulator.payloadSize(), &f.header, &f.body)) {
    f.status = FrameStatus::Malformed;
    f.body = std::monostate{};
  }
  switch (f.status) {
    case FrameStatus::Ok:
      ++m_counters.framesOk;
      m_counters.bytesInFrames += f.wireBytes;
      track(f);
      break;
    case FrameStatus::BadCrc:
      ++m_counters.framesBadCrc;
      m_counters.bytesSkipped += f.wireBytes;
      break;
    case FrameStatus::Malformed:
    case FrameStatus::Incomplete:
      ++m_counters.framesMalformed;
      m_counters.bytesSkipped += f.wireBytes;
      break;
  }
  out.push_back(std::move(f));
}

void Decoder::track(DecodedFrame& f) {
  const FrameHeader& h = f.header;
  if (!m_haveLast) {
    f.newBoot = true;
  } else if (h.bootId != m_lastBootId) {
    f.newBoot = true;
    ++m_counters.reboots;
    f.missingBefore = h.sequence;
  } else {
    f.missingBefore = static_cast<std::uint16_t>(h.sequence - m_lastSequence - 1u);
  }
  if (f.missingBefore > 0) {
    ++m_counters.seqGaps;
    m_counters.framesMissing += f.missingBefore;
  }
  if (f.newBoot) {
    m_haveTime = false;
    m_timeWraps = 0;
  }
  m_haveLast = true;
  m_lastBootId = h.bootId;
  m_lastSequence = h.sequence;

  switch (h.type) {
    case FrameType::Sample: {
      const std::uint32_t t = std::get<SamplePayload>(f.body).deviceTime_us;
      if (m_haveTime && t < m_lastTime_us) ++m_timeWraps;
      m_haveTime = true;
      m_lastTime_us = t;
      f.deviceTime_us = (m_timeWraps << 32) | t;
      ++m_counters.samples;
      break;
    }
    case FrameType::Status:
      ++m_counters.statusFrames;
      break;
    case FrameType::Identify:
      ++m_counters.identifyFrames;
      break;
    case FrameType::Reply:
      ++m_counters.replies;
      break;
    case FrameType::Calibration:
      ++m_counters.calibrationFrames;
      break;
  }
}

std::vector<DecodedFrame> decodeAll(std::span<const std::uint8_t> bytes,
                                    DecoderCounters* counters) {
  Decoder d;
  std::vector<DecodedFrame> out = d.feed(bytes);
  d.finish(out);
  if (counters) *counters = d.counters();
  return out;
}

}  // namespace turmell::protocol
