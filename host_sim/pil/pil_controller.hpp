// The simulator's controller that is the flight target: every step() sends the measurement frame over
// the link and waits (lockstep) for that tick's command and telemetry frames. A tick whose reply does not
// come within the timeout holds the last command (status "no_reply"); after kMaxMissedReplies in a row, or
// when the peer closes the link, the link is lost: every later tick holds the last command at once (status
// "link_lost"), so a silent target costs a bounded wait and the run still ends with its report.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "firmware/comm/messages.hpp"
#include "host_sim/pil/byte_link.hpp"
#include "host_sim/sim/controller.hpp"

namespace rocket::sim::pil {

class PilController final : public Controller {
 public:
  static constexpr int kMaxMissedReplies = 10;  // consecutive ticks without a reply before the link is lost

  // `link` is connected to the target image; reply_timeout_ms bounds each wait (the pre-flight solve, a
  // cold start, gets 20x that, and without its reply reset() throws std::runtime_error).
  PilController(ByteLink& link, std::string target, int reply_timeout_ms);

  // Config, then Initialize (the pre-flight solve at the scenario's initial state) and its Telemetry.
  void reset(const Scenario& scenario) override;
  ControllerOutput step(double t, const Vec6& measurement) override;
  std::string name() const override { return "pil-" + target_; }

  const std::vector<comm::TelemetryMsg>& telemetry() const { return telemetry_; }  // one per answered tick
  std::int64_t missed_replies() const { return missed_replies_; }  // ticks without a reply (link lost included)
  bool link_lost() const { return link_lost_; }
  const comm::TelemetryMsg& preflight() const { return preflight_; }  // of the pre-flight solve
  const comm::LinkErrorCounters& host_errors() const { return decoder_.errors(); }   // rejected by the host

 private:
  ControllerOutput held(const char* status);  // the last command again, counted as a missed reply
  template <typename Msg>
  void send_message(comm::MessageType type, const Msg& m);
  // Reads frames until the Telemetry of `tick` (and, with cmd, the Command of `tick`) arrived: true; false
  // after timeout_ms. Throws std::runtime_error when the peer closed.
  bool await_reply(std::uint32_t tick, comm::CommandMsg* cmd, comm::TelemetryMsg& tel, int timeout_ms);

  ByteLink& link_;
  std::string target_;
  int reply_timeout_ms_;
  comm::FrameDecoder decoder_{};
  comm::SequenceCheck rx_sequence_{};
  std::uint16_t tx_seq_ = 0;
  std::uint32_t tick_ = 0;
  std::vector<comm::TelemetryMsg> telemetry_;
  comm::TelemetryMsg preflight_{};
  ControllerOutput last_{};  // the last command the target sent (before any: idle thrust_min, nozzle 0)
  int consecutive_missed_ = 0;
  std::int64_t missed_replies_ = 0;
  bool link_lost_ = false;
};

}  // namespace rocket::sim::pil
