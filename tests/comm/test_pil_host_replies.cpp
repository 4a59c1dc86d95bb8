// The host end of PIL (host_sim/pil/pil_controller.cpp) against a scripted target that answers some ticks and
// then falls silent or closes the link: the held command, the statuses, the counters and the bounded wait.
#include <gtest/gtest.h>

#include <chrono>
#include <deque>
#include <set>
#include <stdexcept>
#include <thread>

#include "firmware/comm/frame.hpp"
#include "firmware/comm/messages.hpp"
#include "host_sim/pil/pil_controller.hpp"
#include "host_sim/scenario/scenario.hpp"

namespace rocket::sim::pil {
namespace {

// A target that answers the pre-flight initialization and the measurement ticks in `answered`, with a
// command whose thrust is 100 + tick [N]; after `close_after` ticks it closes the link.
class ScriptedTarget final : public ByteLink {
 public:
  std::set<std::uint32_t> answered;
  std::uint32_t close_after = 0xFFFFFFFFU;
  int waits = 0;  // reads that found nothing and waited for their timeout

  void write_all(const std::uint8_t* data, std::size_t n) override {
    for (std::size_t i = 0; i < n; ++i) {
      comm::DecodeResult r = decoder_.push(data[i]);
      while (r != comm::DecodeResult::NeedMore) {
        if (r == comm::DecodeResult::FrameReady) on_frame(decoder_.frame());
        r = decoder_.poll();
      }
    }
  }

  std::size_t read_some(std::uint8_t* buf, std::size_t cap, int timeout_ms) override {
    if (out_.empty()) {
      if (closed_) throw std::runtime_error("closed");
      ++waits;
      std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
      return 0;
    }
    std::size_t n = 0;
    while (n < cap && !out_.empty()) {
      buf[n++] = out_.front();
      out_.pop_front();
    }
    return n;
  }

 private:
  void on_frame(const comm::Frame& f) {
    if (f.type == comm::MessageType::Initialize) {
      comm::TelemetryMsg tel;
      tel.tick = comm::kPreflightTick;
      send(comm::MessageType::Telemetry, tel);
    } else if (f.type == comm::MessageType::Measurement) {
      comm::MeasurementMsg m;
      ASSERT_TRUE(comm::decode(f.payload.data(), f.length, m));
      if (m.tick >= close_after) closed_ = true;
      if (closed_ || answered.count(m.tick) == 0) return;
      comm::CommandMsg cmd;
      cmd.tick = m.tick;
      cmd.thrust = 100.0 + m.tick;
      cmd.nozzle = 0.01;
      comm::TelemetryMsg tel;
      tel.tick = m.tick;
      send(comm::MessageType::Command, cmd);
      send(comm::MessageType::Telemetry, tel);
    }
  }
  template <typename Msg>
  void send(comm::MessageType type, const Msg& m) {
    std::uint8_t buf[comm::kMaxFrame];
    const std::size_t n = comm::encode_message(type, seq_++, m, buf, sizeof buf);
    out_.insert(out_.end(), buf, buf + n);
  }

  comm::FrameDecoder decoder_{};
  std::deque<std::uint8_t> out_;
  std::uint16_t seq_ = 0;
  bool closed_ = false;
};

constexpr int kTimeoutMs = 5;

TEST(PilHostReplies, ASilentTargetIsHeldThenDeclaredLostWithoutFurtherWaits) {
  ScriptedTarget peer;
  for (std::uint32_t t = 0; t < 5; ++t) peer.answered.insert(t);
  peer.answered.insert(8);  // one late answer between silences: the count of missed replies in a row restarts
  PilController host(peer, "scripted", kTimeoutMs);
  host.reset(reference_scenario());
  for (std::uint32_t t = 0; t < 5; ++t) {
    const ControllerOutput o = host.step(0.0, Vec6::Zero());
    EXPECT_EQ(o.thrust, 100.0 + t);
  }
  for (int t = 5; t < 8; ++t) {
    const ControllerOutput o = host.step(0.0, Vec6::Zero());
    EXPECT_EQ(o.status, "no_reply");
    EXPECT_EQ(o.thrust, 104.0);  // the last command the target sent
    EXPECT_EQ(o.nozzle, 0.01);
  }
  EXPECT_EQ(host.step(0.0, Vec6::Zero()).thrust, 108.0);
  EXPECT_EQ(host.telemetry().size(), 6U);  // one per answered tick
  const int waits_before = peer.waits;
  for (int t = 9; t < 9 + PilController::kMaxMissedReplies; ++t) {
    EXPECT_EQ(host.step(0.0, Vec6::Zero()).status, "no_reply");
  }
  EXPECT_TRUE(host.link_lost());
  EXPECT_EQ(peer.waits - waits_before, PilController::kMaxMissedReplies);
  for (int t = 0; t < 100; ++t) {
    const ControllerOutput o = host.step(0.0, Vec6::Zero());
    EXPECT_EQ(o.status, "link_lost");
    EXPECT_EQ(o.thrust, 108.0);
  }
  EXPECT_EQ(peer.waits - waits_before, PilController::kMaxMissedReplies);  // a lost link costs no more waits
  EXPECT_EQ(host.missed_replies(), 3 + PilController::kMaxMissedReplies + 100);
}

TEST(PilHostReplies, ATargetThatClosesTheLinkIsLostAtOnce) {
  ScriptedTarget peer;
  for (std::uint32_t t = 0; t < 3; ++t) peer.answered.insert(t);
  peer.close_after = 3;
  PilController host(peer, "scripted", kTimeoutMs);
  host.reset(reference_scenario());
  for (int t = 0; t < 3; ++t) EXPECT_EQ(host.step(0.0, Vec6::Zero()).status, "solved") << "tick " << t;
  const ControllerOutput o = host.step(0.0, Vec6::Zero());
  EXPECT_EQ(o.status, "link_lost");
  EXPECT_EQ(o.thrust, 102.0);
  EXPECT_TRUE(host.link_lost());
  EXPECT_EQ(peer.waits, 0);
}

TEST(PilHostReplies, NoReplyToThePreflightInitializationIsAnError) {
  class Silent final : public ByteLink {
   public:
    void write_all(const std::uint8_t*, std::size_t) override {}
    std::size_t read_some(std::uint8_t*, std::size_t, int) override { return 0; }
  } silent;
  PilController host(silent, "silent", kTimeoutMs);
  EXPECT_THROW(host.reset(reference_scenario()), std::runtime_error);
}

}  // namespace
}  // namespace rocket::sim::pil
