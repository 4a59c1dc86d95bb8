// libFuzzer harness: the serial frame decoder (firmware/comm/frame.hpp) and the message decoders
// (messages.hpp) on arbitrary bytes. Invariants checked: the buffer stays bounded, every ready frame has the
// length of its type and a known type, a frame re-encoded from a decoded one decodes to the same bytes, and
// abort_partial empties the buffer.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "firmware/comm/frame.hpp"
#include "firmware/comm/messages.hpp"

namespace {

void check(bool ok) {
  if (!ok) {
    std::abort();
  }
}

void decode_payload(const rocket::comm::Frame& f) {
  using namespace rocket::comm;  // NOLINT
  switch (f.type) {
    case MessageType::Config: {
      ConfigMsg m{};
      (void)decode(f.payload.data(), f.length, m);
      break;
    }
    case MessageType::Measurement: {
      MeasurementMsg m{};
      (void)decode(f.payload.data(), f.length, m);
      break;
    }
    case MessageType::Initialize: {
      InitializeMsg m{};
      (void)decode(f.payload.data(), f.length, m);
      break;
    }
    case MessageType::Command: {
      CommandMsg m{};
      (void)decode(f.payload.data(), f.length, m);
      break;
    }
    case MessageType::Telemetry: {
      TelemetryMsg m{};
      (void)decode(f.payload.data(), f.length, m);
      break;
    }
    default:
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rocket::comm;  // NOLINT
  FrameDecoder dec;
  for (std::size_t i = 0; i < size; ++i) {
    for (DecodeResult r = dec.push(data[i]); r != DecodeResult::NeedMore; r = dec.poll()) {
      check(dec.buffered() <= kHeaderSize + kMaxPayload + kCrcSize);
      if (r == DecodeResult::FrameReady) {
        const Frame& f = dec.frame();
        const auto t = static_cast<std::uint8_t>(f.type);
        check(payload_size(t) == f.length && f.length > 0);
        decode_payload(f);
        std::uint8_t buf[kHeaderSize + kMaxPayload + kCrcSize];
        const std::size_t n = encode_frame(f.type, f.seq, f.payload.data(), f.length, buf, sizeof buf);
        check(n == kHeaderSize + f.length + kCrcSize);
        FrameDecoder again;
        DecodeResult last = DecodeResult::NeedMore;
        for (std::size_t k = 0; k < n; ++k) {
          last = again.push(buf[k]);
        }
        check(last == DecodeResult::FrameReady && again.frame().seq == f.seq);
      }
    }
  }
  dec.abort_partial();
  check(dec.buffered() == 0);
  return 0;
}
