// libFuzzer target for the device-stream decoder and the firmware's command parser. Besides
// crashes and sanitizer reports it traps on broken invariants: the byte accounting, the
// independence from chunking, and that every Ok frame re-encodes to exactly its input bytes.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <variant>
#include <vector>

#include "turmell/protocol/Decoder.h"
#include "turmell/protocol/Encoder.h"

using namespace turmell::protocol;

namespace {

void check(bool condition) {
  if (!condition) __builtin_trap();
}

std::vector<std::uint8_t> reencode(const DecodedFrame& f) {
  return std::visit(
      [&](const auto& p) -> std::vector<std::uint8_t> {
        if constexpr (std::is_same_v<std::decay_t<decltype(p)>, std::monostate>) {
          return {};
        } else {
          return encodeFrame(f.header.bootId, f.header.sequence, p);
        }
      },
      f.body);
}

bool sameFrame(const DecodedFrame& a, const DecodedFrame& b) {
  return a.status == b.status && a.streamOffset == b.streamOffset && a.wireBytes == b.wireBytes &&
         a.missingBefore == b.missingBefore && a.newBoot == b.newBoot &&
         a.deviceTime_us == b.deviceTime_us && a.header.bootId == b.header.bootId &&
         a.header.sequence == b.header.sequence;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> input(data, size);

  Decoder whole;
  std::vector<DecodedFrame> frames = whole.feed(input);
  const DecoderCounters& c = whole.counters();
  check(c.bytesTotal == size);
  check(c.bytesTotal == c.bytesInFrames + c.bytesSkipped + whole.pendingBytes());
  whole.finish(frames);
  check(c.bytesTotal == c.bytesInFrames + c.bytesSkipped);
  check(c.framesOk + c.framesBad() == frames.size());

  std::uint64_t at = 0;
  for (const DecodedFrame& f : frames) {
    check(f.streamOffset >= at);
    at = f.streamOffset + f.wireBytes;
    check(at <= size);
    if (f.ok()) {
      const std::vector<std::uint8_t> again = reencode(f);
      check(again.size() == f.wireBytes);
      check(std::memcmp(again.data(), data + f.streamOffset, again.size()) == 0);
    }
  }

  // The same input in chunks whose sizes come from the input itself.
  Decoder chunked;
  std::vector<DecodedFrame> parts;
  std::size_t pos = 0;
  std::size_t k = 0;
  while (pos < size) {
    const std::size_t n = std::min<std::size_t>(1 + data[k++ % size] % 97, size - pos);
    chunked.feed(input.subspan(pos, n), parts);
    pos += n;
  }
  chunked.finish(parts);
  check(chunked.counters() == whole.counters());
  check(parts.size() == frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) check(sameFrame(parts[i], frames[i]));

  // The firmware side: the command accumulator with its small buffer and the command parser.
  FrameAccumulator<kCommandHeaderBytes + kCalibrationBlockBytes + kCrcBytes + 8> rx;
  for (std::size_t i = 0; i < size; ++i) {
    if (rx.push(data[i]) == PushEvent::FrameDone && rx.status() == FrameStatus::Ok) {
      CommandPayload cmd;
      if (parseCommand(rx.payload(), rx.payloadSize(), &cmd) == CommandResult::Ok) {
        const std::vector<std::uint8_t> again = encodeCommand(cmd);
        check(again.size() == rx.wireSize());
      }
    }
  }
  return 0;
}
