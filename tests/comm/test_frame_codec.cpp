// The PIL frame codec (firmware/comm/): CRC, payload round trips, the decoder on clean, split, corrupted,
// truncated and random input, the sequence check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "firmware/comm/messages.hpp"

namespace rocket::comm {
namespace {

std::vector<std::uint8_t> measurement_frame(std::uint16_t seq, std::uint32_t tick, double base = 1.0) {
  MeasurementMsg m;
  m.tick = tick;
  for (std::size_t i = 0; i < 6; ++i) m.state[i] = base + 0.25 * static_cast<double>(i);
  std::vector<std::uint8_t> out(kMaxFrame);
  out.resize(encode_message(MessageType::Measurement, seq, m, out.data(), out.size()));
  return out;
}

// Feeds bytes; returns the frames delivered.
std::vector<Frame> feed(FrameDecoder& d, const std::vector<std::uint8_t>& bytes) {
  std::vector<Frame> frames;
  for (std::uint8_t b : bytes) {
    DecodeResult r = d.push(b);
    while (r != DecodeResult::NeedMore) {
      if (r == DecodeResult::FrameReady) frames.push_back(d.frame());
      r = d.poll();
    }
  }
  return frames;
}

TEST(Crc16, CheckValue) {
  const std::uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc16(text, sizeof text), 0x29B1U);
  EXPECT_EQ(crc16(text, 0), kCrcInit);
}

TEST(Messages, RoundTripAllTypes) {
  std::uint8_t buf[kMaxPayload];
  ConfigMsg c{0.02, 400.0, 30.0, 10.0, 1.0, 9.81, 0.0, 600.0, 0.4, 750};
  ASSERT_EQ(encode(c, buf, sizeof buf), payload_size(static_cast<std::uint8_t>(MessageType::Config)));
  ConfigMsg c2;
  ASSERT_TRUE(decode(buf, 76, c2));
  EXPECT_EQ(c2.pad_x, 400.0);
  EXPECT_EQ(c2.nozzle_max, 0.4);
  EXPECT_EQ(c2.link_timeout_ms, 750U);

  MeasurementMsg m;
  m.tick = 77;
  m.state = {1.5, -2.0, 0.125, std::numeric_limits<double>::quiet_NaN(), 1e300, -0.0};
  ASSERT_EQ(encode(m, buf, sizeof buf), 52U);
  MeasurementMsg m2;
  ASSERT_TRUE(decode(buf, 52, m2));
  EXPECT_EQ(m2.tick, 77U);
  EXPECT_EQ(m2.state[0], 1.5);
  EXPECT_TRUE(std::isnan(m2.state[3]));  // carried bit-exactly; rejecting it is the controller's job
  EXPECT_EQ(m2.state[4], 1e300);
  EXPECT_TRUE(std::signbit(m2.state[5]));

  CommandMsg k{9, 321.5, -0.25, 2, LinkState::Fallback};
  ASSERT_EQ(encode(k, buf, sizeof buf), 22U);
  CommandMsg k2;
  ASSERT_TRUE(decode(buf, 22, k2));
  EXPECT_EQ(k2.thrust, 321.5);
  EXPECT_EQ(k2.nozzle, -0.25);
  EXPECT_EQ(k2.status, 2U);
  EXPECT_EQ(k2.link, LinkState::Fallback);

  TelemetryMsg t;
  t.tick = 5;
  t.cost_total = 4000000;
  t.qp_iterations = 7;
  t.kkt = 1e-9;
  t.bad_sequence = 3;
  t.stack_used = 4096;
  ASSERT_EQ(encode(t, buf, sizeof buf), 56U);
  TelemetryMsg t2;
  ASSERT_TRUE(decode(buf, 56, t2));
  EXPECT_EQ(t2.cost_total, 4000000U);
  EXPECT_EQ(t2.qp_iterations, 7U);
  EXPECT_EQ(t2.kkt, 1e-9);
  EXPECT_EQ(t2.bad_sequence, 3U);
  EXPECT_EQ(t2.stack_used, 4096U);

  InitializeMsg in;
  in.sqp_iterations = 30;
  in.state = {100.0, 600.0, 1.04, 0.0, -0.5, std::numeric_limits<double>::infinity()};
  ASSERT_EQ(encode(in, buf, sizeof buf), payload_size(static_cast<std::uint8_t>(MessageType::Initialize)));
  InitializeMsg in2;
  ASSERT_TRUE(decode(buf, 52, in2));
  EXPECT_EQ(in2.sqp_iterations, 30U);
  EXPECT_EQ(in2.state[2], 1.04);
  EXPECT_EQ(in2.state[4], -0.5);
  EXPECT_TRUE(std::isinf(in2.state[5]));  // carried; rejecting it is the controller's job
}

TEST(Messages, InitializeIterationCapValidated) {
  std::uint8_t buf[kMaxPayload];
  InitializeMsg in;
  InitializeMsg out;
  for (std::uint32_t bad : {0U, kMaxPreflightIterations + 1U, 0xFFFFFFFFU}) {
    in.sqp_iterations = bad;
    ASSERT_EQ(encode(in, buf, sizeof buf), 52U);
    EXPECT_FALSE(decode(buf, 52, out)) << bad;
  }
  in.sqp_iterations = kMaxPreflightIterations;
  ASSERT_EQ(encode(in, buf, sizeof buf), 52U);
  EXPECT_TRUE(decode(buf, 52, out));
  EXPECT_FALSE(decode(buf, 51, out));  // wrong size
  EXPECT_STREQ(to_string(MessageType::Initialize), "initialize");
}

TEST(Messages, InvalidContentRejected) {
  std::uint8_t buf[kMaxPayload];
  ConfigMsg c{0.02, 400.0, -30.0, 10.0, 1.0, 9.81, 0.0, 600.0, 0.4, 1000};  // negative mass
  ASSERT_GT(encode(c, buf, sizeof buf), 0U);
  ConfigMsg out;
  EXPECT_FALSE(decode(buf, 76, out));
  EXPECT_FALSE(decode(buf, 75, out));  // wrong size
  CommandMsg k{1, 1.0, 0.0, 0, LinkState::Ok};
  ASSERT_EQ(encode(k, buf, sizeof buf), 22U);
  buf[21] = 7;  // no such link state
  CommandMsg k2;
  EXPECT_FALSE(decode(buf, 22, k2));
}

TEST(FrameEncoder, RejectsMismatchedLengthAndSmallBuffer) {
  std::uint8_t payload[kMaxPayload] = {};
  std::uint8_t out[kMaxFrame];
  EXPECT_EQ(encode_frame(MessageType::Measurement, 0, payload, 51, out, sizeof out), 0U);
  EXPECT_EQ(encode_frame(MessageType::Measurement, 0, payload, 52, out, 20), 0U);
  EXPECT_EQ(encode_frame(MessageType::Measurement, 0, payload, 52, out, sizeof out), 60U);
}

TEST(FrameDecoder, CleanStreamByteByByte) {
  FrameDecoder d;
  std::vector<std::uint8_t> stream;
  for (std::uint16_t s = 0; s < 20; ++s) {
    const auto f = measurement_frame(s, 100U + s);
    stream.insert(stream.end(), f.begin(), f.end());
  }
  const auto frames = feed(d, stream);
  ASSERT_EQ(frames.size(), 20U);
  for (std::uint16_t s = 0; s < 20; ++s) {
    EXPECT_EQ(frames[s].seq, s);
    EXPECT_EQ(frames[s].type, MessageType::Measurement);
    MeasurementMsg m;
    ASSERT_TRUE(decode(frames[s].payload.data(), frames[s].length, m));
    EXPECT_EQ(m.tick, 100U + s);
  }
  EXPECT_EQ(d.errors().total(), 0U);
  EXPECT_EQ(d.errors().skipped_bytes, 0U);
  EXPECT_EQ(d.frames_ok(), 20U);
}

TEST(FrameDecoder, EveryCorruptedBitIsRejectedAndTheNextFrameSurvives) {
  const auto good = measurement_frame(1, 5);
  const auto next = measurement_frame(2, 6);
  for (std::size_t byte = 0; byte < good.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      auto bad = good;
      bad[byte] = static_cast<std::uint8_t>(bad[byte] ^ (1U << bit));
      std::vector<std::uint8_t> stream = bad;
      stream.insert(stream.end(), next.begin(), next.end());
      FrameDecoder d;
      const auto frames = feed(d, stream);
      ASSERT_GE(frames.size(), 1U) << "byte " << byte << " bit " << bit;
      EXPECT_EQ(frames.back().seq, 2U) << "byte " << byte << " bit " << bit;
      // The corrupted frame itself is never delivered.
      for (const Frame& f : frames) {
        MeasurementMsg m;
        ASSERT_TRUE(decode(f.payload.data(), f.length, m));
        EXPECT_EQ(m.tick, 6U) << "byte " << byte << " bit " << bit;
      }
    }
  }
}

TEST(FrameDecoder, ReasonsAreCounted) {
  {
    auto f = measurement_frame(0, 1);
    f[f.size() - 1] ^= 0x40U;
    FrameDecoder d;
    EXPECT_TRUE(feed(d, f).empty());
    EXPECT_EQ(d.errors().bad_crc, 1U);
  }
  {
    auto f = measurement_frame(0, 1);
    f[2] = 51;  // length does not match the type
    FrameDecoder d;
    EXPECT_TRUE(feed(d, f).empty());
    EXPECT_EQ(d.errors().bad_length, 1U);
  }
  {
    auto f = measurement_frame(0, 1);
    f[3] = 0x77;  // no such type
    FrameDecoder d;
    EXPECT_TRUE(feed(d, f).empty());
    EXPECT_EQ(d.errors().bad_type, 1U);
  }
  {
    auto f = measurement_frame(0, 1);
    f.resize(f.size() - 5);  // truncated, then the link goes quiet
    FrameDecoder d;
    EXPECT_TRUE(feed(d, f).empty());
    d.abort_partial();
    EXPECT_EQ(d.errors().truncated, 1U);
    EXPECT_EQ(d.buffered(), 0U);
  }
}

TEST(FrameDecoder, TruncatedFrameFollowedByAGoodOne) {
  auto cut = measurement_frame(3, 1);
  cut.resize(30);
  auto stream = cut;
  const auto good = measurement_frame(4, 2);
  stream.insert(stream.end(), good.begin(), good.end());
  FrameDecoder d;
  const auto frames = feed(d, stream);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0].seq, 4U);
  EXPECT_GE(d.errors().bad_crc + d.errors().bad_length + d.errors().bad_type, 1U);
}

TEST(FrameDecoder, GarbageBetweenFramesIsSkipped) {
  std::vector<std::uint8_t> stream = {0x00, 0xA5, 0x11, 0xA5, 0xA5};
  const auto f = measurement_frame(9, 9);
  stream.insert(stream.end(), f.begin(), f.end());
  FrameDecoder d;
  const auto frames = feed(d, stream);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0].seq, 9U);
  EXPECT_EQ(d.errors().skipped_bytes, 5U);
}

// Fuzz: random bytes, random splices of valid frames with random corruption. Every delivered frame must
// carry a valid CRC over what the encoder could have produced (decodes, known type and length), and the
// decoder never stalls: a clean frame after the noise is always delivered.
TEST(FrameDecoder, FuzzedStreams) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::uint8_t> stream;
    const int pieces = 1 + trial % 5;
    for (int p = 0; p < pieces; ++p) {
      if (byte(rng) < 100) {
        for (int k = byte(rng) % 40; k > 0; --k) stream.push_back(static_cast<std::uint8_t>(byte(rng)));
      } else {
        auto f = measurement_frame(static_cast<std::uint16_t>(p), static_cast<std::uint32_t>(trial));
        if (byte(rng) < 128) f[static_cast<std::size_t>(byte(rng)) % f.size()] ^= static_cast<std::uint8_t>(1 + byte(rng) % 255);
        if (byte(rng) < 64) f.resize(static_cast<std::size_t>(byte(rng)) % f.size());
        stream.insert(stream.end(), f.begin(), f.end());
      }
    }
    const auto sentinel = measurement_frame(999, 424242);
    // Flush any partial frame the noise left open, as the receive timeout would.
    FrameDecoder d;
    const auto frames = feed(d, stream);
    for (const Frame& f : frames) {
      ASSERT_EQ(f.length, payload_size(static_cast<std::uint8_t>(f.type)));
    }
    d.abort_partial();
    const auto last = feed(d, sentinel);
    ASSERT_EQ(last.size(), 1U) << "trial " << trial;
    EXPECT_EQ(last[0].seq, 999U);
  }
}

TEST(SequenceCheck, AcceptsNewerFramesCountsLossesDropsRepeatsAndOlderFrames) {
  LinkErrorCounters e;
  SequenceCheck s;
  EXPECT_TRUE(s.accept(10, e));
  EXPECT_TRUE(s.accept(11, e));
  EXPECT_FALSE(s.accept(11, e));  // repeat (duplicated frame)
  EXPECT_TRUE(s.accept(14, e));   // 12 and 13 lost: the link goes on with the newest frame
  EXPECT_EQ(e.lost, 2U);
  EXPECT_FALSE(s.accept(12, e));  // older: overtaken by 14 (reordered)
  EXPECT_TRUE(s.accept(15, e));   // and the link goes on
  EXPECT_EQ(e.bad_sequence, 2U);
  EXPECT_EQ(e.lost, 2U);
  s.reset();
  EXPECT_TRUE(s.accept(0xFFFF, e));
  EXPECT_TRUE(s.accept(0, e));       // wraps
  EXPECT_FALSE(s.accept(0x8001, e)); // half the sequence space ahead: treated as older
  EXPECT_TRUE(s.accept(0x7FFF, e));  // the most a frame can be ahead
  EXPECT_EQ(e.lost, 2U + 0x7FFEU);
}

}  // namespace
}  // namespace rocket::comm
