#pragma once
// Framing of the processor-in-the-loop serial link.
//
//   offset  size  field
//   0       1     sync 0 = 0xA5
//   1       1     sync 1 = 0x5A
//   2       1     payload length L (must equal the fixed length of the message type)
//   3       1     message type (MessageType)
//   4       2     sequence number, little endian (per direction, +1 per frame)
//   6       L     payload (wire.hpp encoding)
//   6+L     2     CRC-16/CCITT-FALSE over bytes 2 .. 5+L, little endian
//
// FrameDecoder consumes a byte stream; a frame is delivered only when sync, type, length and CRC all
// check. On a bad frame it counts the reason and re-scans from the byte after the bad frame's first
// byte, so a corrupted frame costs at most itself.

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/comm/crc16.hpp"

namespace rocket::comm {

inline constexpr std::uint8_t kSync0 = 0xA5U;
inline constexpr std::uint8_t kSync1 = 0x5AU;
inline constexpr std::size_t kHeaderSize = 6;   // sync x2, length, type, sequence x2
inline constexpr std::size_t kCrcSize = 2;
inline constexpr std::size_t kMaxPayload = 96;  // [bytes]
inline constexpr std::size_t kMaxFrame = kHeaderSize + kMaxPayload + kCrcSize;

enum class MessageType : std::uint8_t {
  Config = 1,       // host -> target: vehicle, pad, tick; (re)configures the controller
  Measurement = 2,  // host -> target: the measured state of one tick
  Command = 3,      // target -> host: actuator command + controller status
  Telemetry = 4,    // target -> host: solver statistics, cost counters, link error counters
  Initialize = 5,   // host -> target: the expected initial state; the pre-flight solve, before the ticks
};

constexpr const char* to_string(MessageType t) {
  switch (t) {
    case MessageType::Config: return "config";
    case MessageType::Measurement: return "measurement";
    case MessageType::Command: return "command";
    case MessageType::Telemetry: return "telemetry";
    case MessageType::Initialize: return "initialize";
  }
  return "unknown";
}

// [bytes] the one valid payload length of each type (0: unknown type).
constexpr std::size_t payload_size(std::uint8_t type) {
  switch (type) {
    case static_cast<std::uint8_t>(MessageType::Config): return 76;
    case static_cast<std::uint8_t>(MessageType::Measurement): return 52;
    case static_cast<std::uint8_t>(MessageType::Command): return 22;
    case static_cast<std::uint8_t>(MessageType::Telemetry): return 56;
    case static_cast<std::uint8_t>(MessageType::Initialize): return 52;
    default: return 0;
  }
}

// Writes one frame into out (capacity cap); returns its size, or 0 when the payload length does not
// match the type or the frame does not fit.
inline std::size_t encode_frame(MessageType type, std::uint16_t seq, const std::uint8_t* payload, std::size_t len,
                                std::uint8_t* out, std::size_t cap) {
  const auto t = static_cast<std::uint8_t>(type);
  if (len != payload_size(t) || len > kMaxPayload || kHeaderSize + len + kCrcSize > cap) return 0;
  out[0] = kSync0;
  out[1] = kSync1;
  out[2] = static_cast<std::uint8_t>(len);
  out[3] = t;
  out[4] = static_cast<std::uint8_t>(seq & 0xFFU);
  out[5] = static_cast<std::uint8_t>(seq >> 8);
  for (std::size_t i = 0; i < len; ++i) out[kHeaderSize + i] = payload[i];
  const std::uint16_t crc = crc16(out + 2, kHeaderSize - 2 + len);
  out[kHeaderSize + len] = static_cast<std::uint8_t>(crc & 0xFFU);
  out[kHeaderSize + len + 1] = static_cast<std::uint8_t>(crc >> 8);
  return kHeaderSize + len + kCrcSize;
}

struct Frame {
  MessageType type = MessageType::Config;
  std::uint16_t seq = 0;
  std::uint8_t length = 0;
  std::array<std::uint8_t, kMaxPayload> payload{};
};

enum class DecodeResult : std::uint8_t {
  NeedMore,    // no complete frame yet
  FrameReady,  // frame() holds a checked frame
  BadType,     // unknown message type (frame dropped)
  BadLength,   // length does not match the type (frame dropped)
  BadCrc,      // CRC mismatch (frame dropped)
};

constexpr const char* to_string(DecodeResult r) {
  switch (r) {
    case DecodeResult::NeedMore: return "need_more";
    case DecodeResult::FrameReady: return "frame_ready";
    case DecodeResult::BadType: return "bad_type";
    case DecodeResult::BadLength: return "bad_length";
    case DecodeResult::BadCrc: return "bad_crc";
  }
  return "unknown";
}

// Rejected input, by reason.
struct LinkErrorCounters {
  std::uint32_t bad_crc = 0;
  std::uint32_t bad_length = 0;
  std::uint32_t bad_type = 0;
  std::uint32_t bad_sequence = 0;  // repeated or older (reordered) frames, dropped by the receiver's SequenceCheck
  std::uint32_t lost = 0;          // frames the sequence skipped over (never arrived), counted by SequenceCheck
  std::uint32_t truncated = 0;     // partial frame abandoned (abort_partial(), e.g. on a receive timeout)
  std::uint32_t skipped_bytes = 0; // bytes outside any frame while hunting for sync
  std::uint32_t total() const { return bad_crc + bad_length + bad_type + bad_sequence + truncated; }
};

// Byte-stream decoder. Bytes go in with push(); a result other than NeedMore may leave further complete
// frames or errors in the buffer: call poll() until it returns NeedMore before pushing the next byte.
class FrameDecoder {
 public:
  DecodeResult push(std::uint8_t byte) {
    if (n_ == buf_.size()) drop(1);  // cannot happen with checked lengths; keeps the buffer bounded
    buf_[n_++] = byte;
    return poll();
  }

  // Scans the buffered bytes: hunts for sync, checks type, length and CRC. A bad frame costs its first
  // byte only; the scan restarts after it, so a frame that follows a corrupted one is still found.
  DecodeResult poll() {
    for (;;) {
      if (n_ == 0) return DecodeResult::NeedMore;
      if (buf_[0] != kSync0) {
        ++errors_.skipped_bytes;
        drop(1);
        continue;
      }
      if (n_ < 2) return DecodeResult::NeedMore;
      if (buf_[1] != kSync1) {
        ++errors_.skipped_bytes;
        drop(1);
        continue;
      }
      if (n_ < 4) return DecodeResult::NeedMore;
      const std::size_t expected = payload_size(buf_[3]);
      if (expected == 0) {
        ++errors_.bad_type;
        drop(1);
        return DecodeResult::BadType;
      }
      if (buf_[2] != expected) {
        ++errors_.bad_length;
        drop(1);
        return DecodeResult::BadLength;
      }
      const std::size_t total = kHeaderSize + expected + kCrcSize;
      if (n_ < total) return DecodeResult::NeedMore;
      const std::uint16_t crc = crc16(buf_.data() + 2, kHeaderSize - 2 + expected);
      const auto got = static_cast<std::uint16_t>(buf_[kHeaderSize + expected] |
                                                  (buf_[kHeaderSize + expected + 1] << 8));
      if (crc != got) {
        ++errors_.bad_crc;
        drop(1);
        return DecodeResult::BadCrc;
      }
      frame_.type = static_cast<MessageType>(buf_[3]);
      frame_.seq = static_cast<std::uint16_t>(buf_[4] | (buf_[5] << 8));
      frame_.length = static_cast<std::uint8_t>(expected);
      for (std::size_t i = 0; i < expected; ++i) frame_.payload[i] = buf_[kHeaderSize + i];
      drop(total);
      ++frames_ok_;
      return DecodeResult::FrameReady;
    }
  }

  // The input stopped (receive timeout): a partial frame in the buffer is dropped and counted as truncated.
  void abort_partial() {
    if (n_ > 0) ++errors_.truncated;
    n_ = 0;
  }

  std::size_t buffered() const { return n_; }
  const Frame& frame() const { return frame_; }
  const LinkErrorCounters& errors() const { return errors_; }
  LinkErrorCounters& errors() { return errors_; }
  std::uint32_t frames_ok() const { return frames_ok_; }

 private:
  void drop(std::size_t k) {
    for (std::size_t i = k; i < n_; ++i) buf_[i - k] = buf_[i];
    n_ -= k;
  }

  std::array<std::uint8_t, kMaxFrame> buf_{};
  std::size_t n_ = 0;
  Frame frame_{};
  LinkErrorCounters errors_{};
  std::uint32_t frames_ok_ = 0;
};

// Receiver side of the 16-bit frame sequence: a frame newer than the last accepted one (ahead by 1 to 32767,
// modulo 2^16) is accepted and the frames it skips are counted lost; a repeated or older frame (a duplicate,
// or one overtaken by a newer frame) is dropped. After a loss the link goes on with the newest frame; the
// first frame after reset() is accepted as is.
class SequenceCheck {
 public:
  bool accept(std::uint16_t seq, LinkErrorCounters& errors) {
    const auto ahead = static_cast<std::uint16_t>(seq - last_);  // forward distance, modulo 2^16
    if (have_ && (ahead == 0U || ahead > 0x7FFFU)) {
      ++errors.bad_sequence;
      return false;
    }
    if (have_) errors.lost += static_cast<std::uint32_t>(ahead - 1U);
    have_ = true;
    last_ = seq;
    return true;
  }
  void reset() { have_ = false; }

 private:
  bool have_ = false;
  std::uint16_t last_ = 0;
};

}  // namespace rocket::comm
